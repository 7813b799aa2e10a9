// Luminary's Executive, Waitlist, alarms and restarts, running on the agc::Machine.
//
// Reads:    TIME3 (waitlist time base), TIME2/TIME1 (TBASEs), channel 32 (handed to the DSKY
//           driver's PROCEEDE in T4RUPT).
// Writes:   channel 11 bit 2 (COMP ACTY), TIME3 (next task), TIME4 (T4RUPT cycle), restart
//           channel masks (11-14). Channel 10 (relay words) is written by the DSKY driver that
//           T4RUPT calls (DskyDriver: Pinball's DSPTAB and DSPOUT).
// Schedules: the jobs and tasks programs ask for; after a restart, the jobs and tasks of the
//           active restart groups. (PROCKEY on a PRO press is made by the DSKY driver.)
// Alarms:   01201 (no VAC area), 01202 (no core set), 01203 (waitlist full): BAILOUT;
//           01204 (waitlist delta time <= 0): P00DOO; ALARM/BAILOUT/P00DOO for programs.
//
// Core sets: 8 (set 0 holds the running job); VAC areas: 5. A job's PRIORITY word is its
// priority in bits 14-10 plus its VAC address in bits 9-1 (NOVAC: LOC(MPAC)-36 = 0110), and
// every comparison uses the whole word, as EXECUTIVE.agc does: at equal priority a job with a
// higher VAC area outranks one with a lower, and an interpretive (FINDVAC) job a NOVAC job.
// Source: Luminary099 EXECUTIVE.agc, WAITLIST.agc, T4RUPT_PROGRAM.agc, ALARM_AND_ABORT.agc,
// FRESH_START_AND_RESTART.agc, PHASE_TABLE_MAINTENANCE.agc, RESTARTS_ROUTINE.agc.
#pragma once

#include <lmg/agc/machine.hpp>
#include <lmg/executive/dsky_driver.hpp>
#include <lmg/executive/job.hpp>
#include <lmg/executive/restart.hpp>
#include <lmg/executive/trace.hpp>
#include <lmg/fixedpoint/word.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lmg::exec {

/// An interrupt routine's body: its effects, done when the interrupt is taken, and its MCT (the
/// RUPT sequence, lead-in and RESUME are added by the executive).
using InterruptBody = std::function<Mct(Executive&)>;

/// Executive counters for reports.
struct ExecStats {
    std::uint64_t jobsCreated = 0;
    std::uint64_t jobsEnded = 0;
    std::uint64_t jobSwitches = 0;
    std::uint64_t tasksDispatched = 0;
    std::uint64_t alarms = 0;
    std::uint64_t softwareRestarts = 0;
    std::uint64_t hardwareRestarts = 0;
    int maxCoreSets = 0; //!< most core sets in use at once
    int maxVacAreas = 0;
    int maxTasks = 0;
};

/// One waitlist entry, for inspection.
struct WaitlistEntry {
    Mct dueTick;           //!< TIME3 tick (centisecond since power-on) it is due
    std::string_view name; //!< "ENDTASK" for an empty slot
    bool endTask;
};

class Executive final : public agc::Software {
  public:
    static constexpr int kCoreSets = 8;
    static constexpr int kVacAreas = 5;
    static constexpr int kTaskSlots = 9;
    static constexpr int kGroups = 6;
    /// FIXLOC of the VAC areas: VAC1 = 0401, each area 44 words (LTHVACA) [D].
    static constexpr std::array<std::uint16_t, kVacAreas> kVacAddress = {0401, 0455, 0531, 0605,
                                                                         0661};
    /// The low nine bits of a NOVAC job's PRIORITY: FAKEPRET = LOC(MPAC) - 36D = 0154 - 044 [D].
    static constexpr std::uint16_t kNovacAddress = 0110;
    /// ENDTASK interval: NEG1/2 entered in LST1 means 8192 cs [D].
    static constexpr Mct kEndTaskInterval = 8192;

    explicit Executive(agc::Machine& machine);
    ~Executive() override;
    Executive(const Executive&) = delete;
    Executive& operator=(const Executive&) = delete;

    agc::Machine& machine() { return machine_; }
    const agc::Machine& machine() const { return machine_; }
    Mct now() const { return machine_.now(); }
    /// Runs the machine (and so the software) to MCT `until`.
    void runUntil(Mct until) { machine_.run(until); }

    /// SLAP1/DOFSTART: a fresh start. Clears FAILREG, REDOCTR, every restart group, the core
    /// sets, VAC areas and waitlist; starts T3/T4/T5 as STARTSB1 does.
    void freshStart();

    // ---- jobs (EXECUTIVE) ----------------------------------------------------------------------
    /// NOVAC: a basic job. False if it could not be made (a BAILOUT 01202 has begun, or one was
    /// already under way): the caller should return at once.
    [[nodiscard]] bool novac(Priority p, JobPtr job);
    /// FINDVAC: an interpretive job needing a VAC area (01201 if none).
    [[nodiscard]] bool findvac(Priority p, JobPtr job);
    /// Cycles of a routine the running job step, task or interrupt routine calls outside the
    /// executive (a display interface routine, a flag subroutine): added to its cost, as the
    /// executive's own calls (NOVAC, WAITLIST, JOBWAKE, ...) are.
    void charge(Mct mct) { callCost_ += mct; }
    /// From an interrupt routine: `mct` more of its work to run as a JASK when it RESUMEs, at
    /// interrupt level but with interrupts enabled, before the interrupted job goes on (the LM
    /// DAP: PAXFILT's "RESUME, IN THE FORM OF A JASK, AT SUPERJOB" up to ENDJASK). Accounted
    /// under the interrupt's name.
    void jask(Mct mct);
    /// JOBWAKE: wakes the first job (in core-set order) sleeping on `key`. False if none.
    bool jobWake(WakeKey key);
    /// The job in core set 0 while it is active, else nullptr.
    const Job* runningJob() const;
    /// The priority of the job in core set 0 (bits 14-10 of its PRIORITY word: what MAKEPLAY's
    /// CA PRIORITY, MASK PRIO37 reads). Only while a job runs.
    Priority runningPriority() const;
    /// Core sets in use (active or asleep) / VAC areas in use.
    int coreSetsInUse() const;
    int vacAreasInUse() const;
    /// Jobs whose name is `name` (in any core set).
    int jobCount(std::string_view name) const;
    /// True while DUMMYJOB runs.
    bool idle() const { return idle_; }

    // ---- tasks (WAITLIST) ----------------------------------------------------------------------
    /// WAITLIST/TWIDDLE: `task` in `dtCs` centiseconds (1..16250). 01203 (BAILOUT) if the list
    /// is full, 01204 (P00DOO) if dtCs <= 0. False if the task was not queued.
    [[nodiscard]] bool waitlist(std::int32_t dtCs, TaskPtr task);
    /// LONGCALL: a task after a delay of any length (chunks of 8192 cs through the waitlist).
    [[nodiscard]] bool longcall(std::int64_t dtCs, TaskPtr task);
    /// KILLTASK: the first queued task whose key() is `key` becomes a null task.
    bool killTask(WakeKey key);
    /// Real tasks on the list (ENDTASK slots not counted).
    int tasksPending() const;
    std::vector<WaitlistEntry> waitlistContents() const;

    // ---- alarms (ALARM_AND_ABORT) --------------------------------------------------------------
    /// ALARM: records the code in FAILREG and lights PROG on the first; no restart.
    void alarm(std::uint16_t code);
    /// BAILOUT: records the code, then a software restart: protected groups are re-established,
    /// everything else is dropped. Takes effect when the running step or interrupt returns.
    void bailout(std::uint16_t code);
    /// P00DOO: records the code and aborts (the installed handler decides; by default every
    /// group is cleared and a software restart leaves the computer idle).
    void poodoo(std::uint16_t code);
    /// FAILREG, FAILREG+1, FAILREG+2 as V05 N09 shows them (the third has bit 15 set once more
    /// alarms have come than there are registers).
    const std::array<fixedpoint::Word, 3>& failreg() const { return failreg_; }
    void clearFailreg();
    /// A store into FAILREG+i (RSET's TS FAILREG, +1, +2 in Pinball's ERROR).
    void setFailreg(int i, fixedpoint::Word w);

    // ---- restart protection --------------------------------------------------------------------
    /// Defines the restart table entry G.P (one RestartPoint for an odd phase, two for even).
    void defineRestart(int group, int phase, RestartPoint first, RestartPoint second = {});
    /// PHASCHNG type A: group G to phase P (0 inactive, 1 redisplay, else the table entry).
    /// `setTbase` stores TIME1 as the group's TBASE; `setLongbase` stores TIME2,TIME1 as LONGBASE.
    void phaseChange(int group, int phase, bool setTbase = false, bool setLongbase = false);
    /// A direct write of -PHASE/PHASE (GNUFAZE5/GNUTFAZ5 in SERVICER, FASTCHNG-style): the same
    /// effect as a type A PHASCHNG at a fraction of its cost.
    void fastPhaseChange(int group, int phase, bool setTbase = false);
    /// PHASCHNG type C: the group restarts `point` (a job here, or a task at TBASE + dt).
    void phaseChangeVariable(int group, RestartPoint point, bool setTbase = false);
    /// PHASCHNG type B: the group restarts the job `point` and the fixed phase's (first) entry.
    void phaseChangeCombined(int group, int fixedPhase, RestartPoint point, bool setTbase = false);
    /// The group's phase (0 inactive); -1 for a variable-only phase.
    int phase(int group) const;
    /// MR.KLEAN-style: groups in `mask` (bit g-1 for group g) become inactive.
    void clearGroups(unsigned mask);
    /// ENEMA requested by the program (SERVIDLE's WHIMPER, V69-style tests).
    void softwareRestart();
    /// REDOCTR: hardware restarts since the fresh start.
    std::uint16_t redoctr() const { return redoctr_; }
    /// Called at every restart after the lists are cleared and before the groups are restarted
    /// (where Pinball kills its monitor and MMDSPLAY makes its job).
    void setRestartHook(std::function<void(Executive&, RestartKind)> hook) {
        restartHook_ = std::move(hook);
    }
    /// The job a G.1 phase restarts (INITDSP, FINDVAC at priority 14).
    void setDisplayRestartJob(std::function<JobPtr()> make) { displayRestart_ = std::move(make); }
    /// What P00DOO does after recording the alarm (GOP00DOO).
    void setPoodooHandler(std::function<void(Executive&, std::uint16_t)> h) {
        poodooHandler_ = std::move(h);
    }
    /// What an ENDTASK dispatch does (SVCT3); returns its MCT. Default: drift flag down, kEndTask.
    void setEndTaskHook(std::function<Mct(Executive&)> h) { endTaskHook_ = std::move(h); }

    // ---- display and interrupts ----------------------------------------------------------------
    /// The display program T4RUPT, ALARM and the restarts drive (not owned; nullptr: none).
    void setDskyDriver(DskyDriver* driver) { dsky_ = driver; }
    DskyDriver* dskyDriver() const { return dsky_; }
    /// Installs an interrupt routine. T3RUPT and T4RUPT belong to the executive and cannot be
    /// replaced; every other vector without a routine just RESUMEs.
    void setInterruptHandler(agc::Interrupt which, InterruptBody body);
    /// The T4JUMP monitors: 0 RCSMONIT, 1 RRAUTCHK, 2 IMUMON (with TNONTEST, C33TEST, GLOCKMON),
    /// 3 DAPT4S. Each returns its MCT.
    void setT4Monitor(int which, std::function<Mct(Executive&)> monitor);

    // ---- tracing and statistics ----------------------------------------------------------------
    /// The event stream goes to `sink` (not owned; nullptr: off).
    void setTraceSink(TraceSink* sink) { trace_ = sink; }
    const ExecStats& execStats() const { return stats_; }
    /// Machine cycles by routine, for load studies: each job's steps (with the executive and
    /// display routines they call) under the job's name, each task under "task NAME", each
    /// interrupt (entry, body and RESUME) under its vector's name (T3RUPT: only the dispatch),
    /// the executive's own switching (ENDOFJOB, EJSCAN, CHANJOB, DUMMYJOB...) under "EXEC" and
    /// restarts under "RESTART". Counter steals are the machine's (CycleStats::stolen). Off
    /// unless setProfiling(true); the accounts are kept from then on.
    void setProfiling(bool on) { profiling_ = on; }
    const std::map<std::string, Mct, std::less<>>& profile() const { return profile_; }

    // ---- agc::Software -------------------------------------------------------------------------
    Mct interruptBegin(agc::Interrupt which) override;
    agc::InterruptChunk interruptContinue(agc::Interrupt which) override;
    void foregroundDone() override;
    agc::ForegroundSegment foregroundNext() override;
    void gojam() override;

  private:
    struct CoreSet {
        JobPtr job;
        bool used = false;
        std::int32_t word = 0; //!< PRIORITY: > 0 active, < 0 asleep (its complement)
        WakeKey wake = 0;
        int vac = -1;
        bool started = false;
    };
    struct Slot {
        Mct due = 0;  //!< TIME3 tick
        TaskPtr task; //!< null: ENDTASK
        bool killed = false;
    };
    struct Group {
        int phase = 0; //!< 0 inactive
        bool variable = false;
        RestartPoint point;
        std::int64_t tbase = 0;    //!< TIME1 cs when TBASE was set
        std::int64_t longbase = 0; //!< TIME2,TIME1 cs when LONGBASE was set
    };
    enum class T3State : std::uint8_t { Idle, Task, Resume };

    bool makeJob(Priority p, JobPtr job, bool vac);
    void setNewJobFrom(int slot);
    int ejscan(std::int32_t above) const;
    void chanjob(int k);
    void emit(EventKind kind, std::string_view name, std::string_view phase, std::uint32_t value,
              std::int32_t arg);
    void emitJob(EventKind kind, const CoreSet& cs, std::uint32_t value, std::int32_t arg);
    void noteUsage();

    bool insertTask(Mct due, TaskPtr task, std::int32_t dtForTrace);
    void writeTime3();
    Mct dispatchTask();
    Mct t4Rupt();

    void recordAlarm(std::uint16_t code);
    Mct performRestart(RestartKind kind);
    void restartGroup(int g);
    void restartPoint(int g, const RestartPoint& p);
    void clearLists();

    agc::Machine& machine_;
    TraceSink* trace_ = nullptr;
    ExecStats stats_;
    bool profiling_ = false;
    std::map<std::string, Mct, std::less<>> profile_;
    /// Recently used profile_ entries, direct-mapped on a few characters of the name and checked
    /// by the whole name: account() runs at every job step and interrupt, and the ordered map's
    /// string comparisons cost more than the work they account.
    struct AccountCache {
        std::string_view name; //!< the entry's key (stored in profile_)
        Mct* value = nullptr;
    };
    std::array<AccountCache, 32> accountCache_{};
    void account(std::string_view name, Mct mct);
    /// The same for a name that never changes at a call site: its entry is looked up once (on
    /// the first nonzero charge, as account() would create it) and kept in `slot`.
    void account(Mct*& slot, std::string_view name, Mct mct);
    Mct* execAccount_ = nullptr;   //!< "EXEC"
    Mct* t3Account_ = nullptr;     //!< "T3RUPT"
    Mct* t4Account_ = nullptr;     //!< "T4RUPT"
    std::array<Mct*, agc::kInterruptCount> interruptAccount_{}; //!< interruptName(i)

    // executive
    std::array<CoreSet, kCoreSets> cores_;
    std::array<bool, kVacAreas> vacUsed_{};
    int newJob_ = 0; //!< NEWJOB: a core set > 0 to switch to at the next CHANG point, else 0
    bool idle_ = true;
    bool inStep_ = false;
    bool stepValid_ = false;
    Step step_{};
    Mct callCost_ = 0; //!< executive calls made during the current step or interrupt
    Mct overhead_ = 0; //!< executive code to run before the next step

    // waitlist
    std::array<Slot, kTaskSlots> list_;
    T3State t3_ = T3State::Idle;
    TaskPtr t3Task_;
    TaskStep t3Step_{};
    bool ruptagn_ = false;

    // T4RUPT (DSRUPTSW's pass counter; its bit 14, "wrote last", is the DSKY driver's)
    int dsruptCount_ = -1; //!< DSRUPTSW's 7..0 counter (-1: -0 after a restart)
    int quickLeft_ = 0;    //!< 20 ms passes left in this 120 ms cycle
    std::array<std::function<Mct(Executive&)>, 4> monitors_;
    DskyDriver* dsky_ = nullptr;

    // interrupts
    std::array<InterruptBody, agc::kInterruptCount> handlers_;
    bool inIsr_ = false;
    Mct jask_ = 0; //!< JASK work the running interrupt routine asked for
    bool abandonForeground_ = false;

    // alarms and restarts
    std::array<fixedpoint::Word, 3> failreg_{};
    std::uint16_t redoctr_ = 0;
    bool restartRequested_ = false;
    RestartKind restartKind_ = RestartKind::Software;
    std::array<Group, kGroups> groups_;
    std::map<std::pair<int, int>, std::pair<RestartPoint, RestartPoint>> table_;
    std::function<void(Executive&, RestartKind)> restartHook_;
    std::function<JobPtr()> displayRestart_;
    std::function<void(Executive&, std::uint16_t)> poodooHandler_;
    std::function<Mct(Executive&)> endTaskHook_;
};

} // namespace lmg::exec
