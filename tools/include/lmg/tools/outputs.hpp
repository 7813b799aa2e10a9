// What a run leaves behind, written from plain data structs that the integration fills: the DSKY
// transcript (stdout, `--transcript FILE`), the closing touchdown summary, the `--summary` JSON
// and the `--telemetry` CSV. docs/outputs.md is the format reference. Files are written
// atomically (atomic_file.hpp).
#pragma once

#include <lmg/tools/crew_runner.hpp>

#include <lmg/agc/dsky.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lmg::tools {

using crew::Cs;

// ---- the summary -------------------------------------------------------------------------------

enum class RunResult { Landed, Crashed, Aborted, OutOfPropellant, Timeout };
/// "landed", "crashed", "aborted", "out_of_propellant", "timeout".
std::string_view resultName(RunResult r);

/// The moment of touchdown. Axes as the issue defines them: + downrange along the approach
/// direction, + crossrange to the right, both from the original targeted site.
struct TouchdownSummary {
    double timeS = 0;              //!< mission time (s since the start of the run)
    double verticalSpeedFps = 0;   //!< descent rate, + downward
    double horizontalSpeedFps = 0; //!< magnitude of the horizontal velocity over the surface
    double downrangeFt = 0;        //!< touchdown point
    double crossrangeFt = 0;
    double missFt = 0;                //!< touchdown point to the final designated site
    double propellantRemainingLb = 0; //!< DPS propellant left
    double hoverTimeRemainingS = 0;   //!< hover time that propellant would have given
};

/// One entry of the event list.
struct SummaryEvent {
    double tS = 0; //!< mission time (s)
    std::string
        event;       //!< runEventName(): PROGRAM, IGNITION, ... ALARM, RESTART, CONTACT, TOUCHDOWN
    int program = 0; //!< the major mode (for PROGRAM: the new one)
    double altitudeFt = 0;             //!< above the terrain at that moment
    std::optional<std::uint16_t> code; //!< ALARM: the code's value (01202)
};
/// A RunEvent as a summary entry; `program` is the major mode at the event (ignored for PROGRAM
/// events, which carry their own).
SummaryEvent summaryEvent(const crew::RunEvent& e, int program, double altitudeFt);

struct RedesignationSummary {
    int elevationClicks = 0;    //!< LPD clicks REDESMON counted, fore/aft
    int azimuthClicks = 0;      //!< left/right
    double siteDownrangeFt = 0; //!< the final designated site
    double siteCrossrangeFt = 0;
    int commanderClicks = 0;     //!< LPD clicks the simulated commander made
    int scriptedClicks = 0;      //!< LPD clicks the crew script and a person made
    int referenceCommands = 0;   //!< the mission's source's command count (0: none given)
    /// The LPD commands REDESMON counted (clicks made before PRO enabled redesignation are not).
    int commands() const { return elevationClicks + azimuthClicks; }
};

struct RunSummary {
    std::string mission; //!< the mission's name
    std::string arith;   //!< "fixed" or "float"
    RunResult result = RunResult::Timeout;
    std::optional<TouchdownSummary> touchdown; //!< none if the vehicle never came down
    std::vector<SummaryEvent> events;
    RedesignationSummary redesignation;
    std::vector<std::uint16_t> alarms; //!< alarm code values in the order raised
};

/// The `--summary` document (keys in the documented order, two-space indent, '\n' at the end).
std::string summaryJson(const RunSummary& s);
/// The closing text block printed after the transcript.
std::string touchdownText(const RunSummary& s);

// ---- telemetry ---------------------------------------------------------------------------------

/// One guidance pass. A value that does not apply in this phase (no LPD angle outside P64, no
/// TTF in P66) is NaN and is written as an empty field. Landing-site axes (docs/outputs.md):
/// Moon-fixed, origin at the original targeted site, up along its local vertical, downrange
/// along the mission's approach direction (horizontal at the site), crossrange to the right.
/// Velocities are on those axes too, fixed: a redesignation does not turn them. Angles follow
/// Klumpp 1968 (Fig. 1, Table 1).
struct TelemetryRow {
    double tS = 0;                 //!< mission time of the pass (s)
    int program = 0;               //!< major mode
    double altitudeFt = 0;         //!< above the terrain (truth)
    double altitudeRateFps = 0;    //!< + up (truth)
    double forwardVelocityFps = 0; //!< horizontal along the approach direction (truth)
    double lateralVelocityFps = 0; //!< horizontal, + right (truth)
    double rangeFt = 0;            //!< horizontal distance to the designated site (truth)
    double ttfS = 0;               //!< the guidance's time to go to the phase target (TTF, < 0)
    double lpdAngleDeg = 0;        //!< the LPD angle the AGC computed (LOOKANGL, N64 R1)
    /// Klumpp's look angle (Fig. 1): the angle between the line of sight to the designated site
    /// and the body -X axis, acos(-UNLRB_0) (truth). 90 deg minus the true LPD angle.
    double lookAngleDeg = 0;
    double depressionAngleDeg =
        0;                  //!< depression of that line of sight below the local horizontal (truth)
    double pitchDeg = 0;    //!< Table 1 pitch: + with the thrust axis tilted back (decelerating)
    double bankDeg = 0;     //!< Table 1 bank: + with the thrust axis tilted to the right
    double throttlePct = 0; //!< thrust, percent of rated
    double massKg = 0;      //!< vehicle mass (truth)
    double siteDownrangeFt = 0; //!< the designated site (landing-site axes)
    double siteCrossrangeFt = 0;
    // Appended for the objectives and the plots (NaN until the run fills them: empty fields).
    double lmDownrangeFt = kNoValue;    //!< LM position, landing-site axes (truth)
    double lmCrossrangeFt = kNoValue;   //!< + right
    double lmUpFt = kNoValue;           //!< above the original site's horizontal plane
    double slantRangeFt = kNoValue;     //!< LM to the designated site, straight line (truth)
    double headingDeg = kNoValue;       //!< Table 1 heading about the vertical, + window to the left
    double thrustN = kNoValue;          //!< DPS thrust (truth)
    double commandedThrustN = kNoValue; //!< thrust desired by guidance (Luminary THROTTLE FC)
    double deltaVUsedFps = kNoValue;    //!< characteristic velocity since ignition, integral F/m dt
    int lpdCommands = -1;               //!< LPD commands counted so far, both axes (-1: empty)

    static constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();
};

/// The CSV header line (with '\n').
std::string telemetryHeader();
/// One CSV row (with '\n').
std::string telemetryRow(const TelemetryRow& r);

/// Collects rows and writes the file at the end.
class TelemetryWriter {
  public:
    void add(const TelemetryRow& r) {
        text_ += telemetryRow(r);
        ++rows_;
    }
    std::size_t rows() const { return rows_; }
    std::string text() const { return telemetryHeader() + text_; }
    void write(const std::string& path) const;

  private:
    std::string text_;
    std::size_t rows_ = 0;
};

// ---- fixed vs float differences -----------------------------------------------------------------

/// One variable at one guidance pass of the shadow comparison (`lmguide compare`, file
/// `shadow.csv` in its output directory): the fixed-point value, the float twin's value computed
/// from the same inputs, and their difference in physical units and in least significant bits of
/// the variable's AGC scale. A vector's components are separate variables (`RGU.x`).
struct CompareRow {
    double tS = 0;        //!< mission time of the pass (s)
    std::string variable; //!< listing name, component suffixed: TTF, RGU.x, UNFC/2.z, LAND.y
    std::string unit;     //!< unit of fixed, float and diff_units: s, ft, ft/s, ft/s2, deg, N, 1
    double fixed = 0;     //!< the AGC word(s) read at their scale, in `unit`
    double floating = 0;  //!< the double twin, in `unit`
    double diffUnits = 0; //!< floating - fixed, in `unit`
    double diffLsb = 0;   //!< floating - fixed, in LSBs of the fixed variable's scale
};

/// "t_s,variable,unit,fixed,float,diff_units,diff_lsb\n"
std::string compareHeader();
/// One CSV row (with '\n'); numbers with 17 significant digits (%.17g), NaN empty.
std::string compareRow(const CompareRow& r);

// ---- the DSKY transcript -----------------------------------------------------------------------

/// One settled state of the display.
struct TranscriptEntry {
    Cs missionCs = 0;
    Cs agcCs = 0;
    agc::dsky::DisplayState display;
};
/// "T+  123.45  AGC 102:42:13.40  PROG 64  VERB 06  NOUN 64  FLASH  R1  15_42  R2 -01120
///  R3 +07520  KEY-REL PROG" (one line, '\n' at the end).
std::string transcriptLine(const TranscriptEntry& e);
/// The AGC clock as hhh:mm:ss.cc.
std::string agcClockText(Cs agcCs);
/// Mission time as "T+  123.45".
std::string missionTimeText(Cs missionCs);

/// Turns the display, observed at every centisecond, into one line per change. DSPOUT sends a
/// display one relay word at a time (every 20 or 120 ms), so a change is taken as settled, and
/// written, once nothing has changed for `settle` cs: longer than the 120 ms between two relay
/// words, shorter than the 0.25 s between a typist's keys. Its time is that of its last relay
/// word. COMP ACTY is left out: it follows every job the Executive runs.
class Transcript {
  public:
    explicit Transcript(Cs settle = 15) : settle_(settle) {}
    void observe(Cs missionCs, Cs agcCs, const agc::dsky::DisplayState& d);
    /// observe() with the display the last call had (the caller knows it unchanged): only a
    /// settled change is written.
    void observeSame(Cs missionCs) {
        if (pending_ && missionCs - pending_->missionCs >= settle_)
            finish();
    }
    /// Writes a change still settling (at the end of the run).
    void finish();
    const std::vector<TranscriptEntry>& entries() const { return entries_; }
    std::string text() const;
    /// Lines written since the last call (for printing as the run goes).
    std::string takeNewText();
    /// Whether takeNewText() would return text (a check without building a string).
    bool hasNewText() const { return printed_ < entries_.size(); }

  private:
    Cs settle_;
    std::optional<TranscriptEntry> last_;    //!< the last display seen
    std::optional<TranscriptEntry> pending_; //!< a change still settling
    std::vector<TranscriptEntry> entries_;
    std::size_t printed_ = 0;
};

/// Two displays are the same for the transcript (everything but COMP ACTY).
bool sameForTranscript(const agc::dsky::DisplayState& a, const agc::dsky::DisplayState& b);

} // namespace lmg::tools
