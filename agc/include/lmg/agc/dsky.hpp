// The DSKY hardware: key codes into channel 15, and the decoder that turns the channel 10
// latching-relay words and the channel 11 lamp bits into what the DSKY shows. Only this
// interface touches the display: a screen is whatever the relay words last latched.
// Sources: Luminary099 PINBALL_GAME__BUTTONS_AND_LIGHTS.agc (DSPTAB layout, relay codes),
// T4RUPT_PROGRAM.agc (RELTAB, DSPOUT), INPUT_OUTPUT_CHANNEL_BIT_DESCRIPTIONS.agc (channels 10, 11),
// FRESH_START_AND_RESTART.agc (DSPTAB+11 bits 4, 6, 9), luminary-descent.md section 6.1.
#pragma once

#include <lmg/agc/bus.hpp>

#include <array>
#include <cstdint>
#include <string>

namespace lmg::agc::dsky {

// ---- keys ---------------------------------------------------------------------------------------

/// 5-bit key codes of the main DSKY (channel 15, KEYRUPT1). PRO is not a key code: it is channel
/// 32 bit 14, sampled by T4RUPT.
namespace key {
inline constexpr std::uint16_t k0 = 020; //!< 10000
inline constexpr std::uint16_t k1 = 001, k2 = 002, k3 = 003, k4 = 004, k5 = 005, k6 = 006, k7 = 007,
                               k8 = 010, k9 = 011;
inline constexpr std::uint16_t kVerb = 021;   //!< 10001
inline constexpr std::uint16_t kReset = 022;  //!< RSET, 10010
inline constexpr std::uint16_t kKeyRel = 031; //!< 11001
inline constexpr std::uint16_t kPlus = 032;   //!< 11010
inline constexpr std::uint16_t kMinus = 033;  //!< 11011
inline constexpr std::uint16_t kEnter = 034;  //!< 11100
inline constexpr std::uint16_t kClear = 036;  //!< 11110
inline constexpr std::uint16_t kNoun = 037;   //!< 11111
} // namespace key

/// The key code of a digit 0-9.
constexpr std::uint16_t digitKey(int d) { return d == 0 ? key::k0 : static_cast<std::uint16_t>(d); }

// ---- relay words --------------------------------------------------------------------------------

/// 5-bit relay codes of the digits 0-9 (blank is 00000).
inline constexpr std::array<std::uint8_t, 10> kDigitRelayCode = {025, 003, 031, 033, 017,
                                                                 036, 034, 023, 035, 037};
/// The character a relay code shows: '0'-'9', ' ' for blank, '?' for a code no digit uses.
constexpr char relayCodeChar(unsigned code) {
    if (code == 0)
        return ' ';
    for (int d = 0; d < 10; ++d)
        if (kDigitRelayCode[static_cast<std::size_t>(d)] == code)
            return static_cast<char>('0' + d);
    return '?';
}
/// The relay code of a character ('0'-'9' or ' ').
constexpr std::uint8_t relayCode(char c) {
    return c >= '0' && c <= '9' ? kDigitRelayCode[static_cast<std::size_t>(c - '0')] : 0;
}

/// One channel 10 word: bits 15-12 select the relay row (1-12), bit 11 is the row's special
/// relay (a sign), bits 10-6 the left and bits 5-1 the right character of the row's pair.
struct RelayWord {
    std::uint8_t row = 0;   //!< 1-014; 0 = no relay word
    bool special = false;   //!< bit 11
    std::uint8_t left = 0;  //!< bits 10-6
    std::uint8_t right = 0; //!< bits 5-1

    constexpr std::uint16_t encode() const {
        return static_cast<std::uint16_t>((row << 11) | (special ? 02000 : 0) |
                                          ((left & 037) << 5) | (right & 037));
    }
    static constexpr RelayWord decode(std::uint16_t w) {
        return {static_cast<std::uint8_t>((w >> 11) & 017), (w & 02000) != 0,
                static_cast<std::uint8_t>((w >> 5) & 037), static_cast<std::uint8_t>(w & 037)};
    }
};

/// The rows (RELTAB: DSPTAB+n is row n+1; DSPTAB+11 is row 12, the lamp row).
namespace row {
inline constexpr std::uint8_t kR3D4D5 = 1;   //!< -R3 sign, R3D4, R3D5
inline constexpr std::uint8_t kR3D2D3 = 2;   //!< +R3 sign, R3D2, R3D3
inline constexpr std::uint8_t kR2D5R3D1 = 3; //!< R2D5, R3D1
inline constexpr std::uint8_t kR2D3D4 = 4;   //!< -R2 sign, R2D3, R2D4
inline constexpr std::uint8_t kR2D1D2 = 5;   //!< +R2 sign, R2D1, R2D2
inline constexpr std::uint8_t kR1D4D5 = 6;   //!< -R1 sign, R1D4, R1D5
inline constexpr std::uint8_t kR1D2D3 = 7;   //!< +R1 sign, R1D2, R1D3
inline constexpr std::uint8_t kR1D1 = 8;     //!< R1D1 (right position only)
inline constexpr std::uint8_t kNoun = 9;     //!< ND1, ND2
inline constexpr std::uint8_t kVerb = 10;    //!< VD1, VD2
inline constexpr std::uint8_t kProg = 11;    //!< MD1, MD2
inline constexpr std::uint8_t kLamps = 12;   //!< indicator lamps (DSPTAB+11)
} // namespace row

/// Row 12 (DSPTAB+11) lamp bits. Bits 4, 6, 9 are [V] (FRESH_START_AND_RESTART); the others
/// follow the LM DSKY lamp assignment [U].
namespace lamp {
inline constexpr std::uint16_t kPrioDisp = 01;
inline constexpr std::uint16_t kNoDap = 02;
inline constexpr std::uint16_t kVel = 04;
inline constexpr std::uint16_t kNoAtt = 010;
inline constexpr std::uint16_t kAlt = 020;
inline constexpr std::uint16_t kGimbalLock = 040;
inline constexpr std::uint16_t kTracker = 0200;
inline constexpr std::uint16_t kProg = 0400;
} // namespace lamp

/// What the DSKY shows.
struct DisplayState {
    std::array<char, 2> prog{' ', ' '};
    std::array<char, 2> verb{' ', ' '};
    std::array<char, 2> noun{' ', ' '};
    std::array<std::array<char, 5>, 3> reg{}; //!< R1-R3 digits
    std::array<char, 3> sign{' ', ' ', ' '};  //!< '+', '-' or ' ' for R1-R3
    std::uint16_t lampRow = 0;                //!< row-12 lamp bits
    bool compActy = false, uplinkActy = false, tempCaution = false, keyRel = false,
         verbNounFlash = false, oprErr = false, restart = false;
    /// Channel 13 bit 10 (TEST ALARMS): the lamp test lights STBY and RESTART with it
    /// (Luminary099 PINBALL VBTSTLTS "CHAN13 BIT10").
    bool testAlarms = false;

    /// The RESTART lamp: the GOJAM latch, or the test-alarm outbit.
    bool restartLamp() const { return restart || testAlarms; }
    /// The STBY lamp as the computer drives it (the test-alarm outbit; standby is not modelled).
    bool stbyLamp() const { return testAlarms; }

    std::string progText() const { return {prog[0], prog[1]}; }
    std::string verbText() const { return {verb[0], verb[1]}; }
    std::string nounText() const { return {noun[0], noun[1]}; }
    /// "+12345", "-00001" or "      ".
    std::string regText(int r) const;
    bool progLight() const { return (lampRow & lamp::kProg) != 0; }
};

/// Decodes the relay-word stream (channel 10), the lamp channel (11) and channel 13's test-alarm
/// bit into a DisplayState, exactly as the latching relays would hold them.
class Decoder final : public OutputObserver {
  public:
    Decoder();
    void channelWritten(Mct t, Channel ch, std::uint16_t value) override;
    void restartLightChanged(Mct t, bool on) override;

    const DisplayState& state() const { return state_; }
    /// Relay words latched so far (row != 0).
    std::uint64_t wordsLatched() const { return words_; }
    /// Counts the calls that may have changed state(): while it stays the same, state() is
    /// unchanged (consumers skip their display comparisons).
    std::uint64_t version() const { return version_; }
    /// The VERB and NOUN digits are visible at t: the DSKY flashes them (1.28 s period, on for
    /// 75 %) while channel 11 bit 6 is on.
    bool verbNounVisible(Mct t) const;
    /// A text picture of the DSKY.
    std::string render() const;

  private:
    void latch(const RelayWord& w);
    std::array<std::uint16_t, 13> rows_{}; //!< last 11 relay bits per row
    DisplayState state_;
    std::uint64_t words_ = 0;
    std::uint64_t version_ = 0;
};

} // namespace lmg::agc::dsky
