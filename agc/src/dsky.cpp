// DSKY relay-word decoder. See dsky.hpp.
#include <lmg/agc/dsky.hpp>

namespace lmg::agc::dsky {

std::string DisplayState::regText(int r) const {
    const auto& d = reg[static_cast<std::size_t>(r)];
    return {sign[static_cast<std::size_t>(r)], d[0], d[1], d[2], d[3], d[4]};
}

Decoder::Decoder() {
    for (auto& r : state_.reg)
        r.fill(' ');
}

void Decoder::channelWritten(Mct t, Channel ch, std::uint16_t value) {
    (void)t;
    if (ch == chan::kOut0 || ch == chan::kDsalmout || ch == chan::kChan13)
        ++version_; // the state may change (a write of the same bits counts too)
    if (ch == chan::kOut0) {
        const RelayWord w = RelayWord::decode(value);
        if (w.row != 0 && w.row <= row::kLamps)
            latch(w);
    } else if (ch == chan::kDsalmout) {
        state_.compActy = (value & ch11::kCompActy) != 0;
        state_.uplinkActy = (value & ch11::kUplinkActy) != 0;
        state_.tempCaution = (value & ch11::kTempCaution) != 0;
        state_.keyRel = (value & ch11::kKeyRel) != 0;
        state_.verbNounFlash = (value & ch11::kVerbNounFlash) != 0;
        state_.oprErr = (value & ch11::kOprErr) != 0;
    } else if (ch == chan::kChan13) {
        state_.testAlarms = (value & ch13::kTestAlarms) != 0;
    }
}

void Decoder::restartLightChanged(Mct t, bool on) {
    (void)t;
    ++version_;
    state_.restart = on;
}

void Decoder::latch(const RelayWord& w) {
    ++words_;
    rows_[w.row] = static_cast<std::uint16_t>(w.encode() & 03777);
    const char l = relayCodeChar(w.left);
    const char r = relayCodeChar(w.right);
    auto& R1 = state_.reg[0];
    auto& R2 = state_.reg[1];
    auto& R3 = state_.reg[2];
    switch (w.row) {
    case row::kR3D4D5:
        R3[3] = l;
        R3[4] = r;
        break;
    case row::kR3D2D3:
        R3[1] = l;
        R3[2] = r;
        break;
    case row::kR2D5R3D1:
        R2[4] = l;
        R3[0] = r;
        break;
    case row::kR2D3D4:
        R2[2] = l;
        R2[3] = r;
        break;
    case row::kR2D1D2:
        R2[0] = l;
        R2[1] = r;
        break;
    case row::kR1D4D5:
        R1[3] = l;
        R1[4] = r;
        break;
    case row::kR1D2D3:
        R1[1] = l;
        R1[2] = r;
        break;
    case row::kR1D1:
        R1[0] = r;
        break;
    case row::kNoun:
        state_.noun = {l, r};
        break;
    case row::kVerb:
        state_.verb = {l, r};
        break;
    case row::kProg:
        state_.prog = {l, r};
        break;
    case row::kLamps:
        state_.lampRow = rows_[row::kLamps];
        break;
    default:
        break;
    }
    // The sign relays: +Rn and -Rn sit in bit 11 of two rows each.
    auto signOf = [this](std::uint8_t plusRow, std::uint8_t minusRow) {
        const bool plus = (rows_[plusRow] & 02000) != 0;
        const bool minus = (rows_[minusRow] & 02000) != 0;
        return plus ? '+' : (minus ? '-' : ' ');
    };
    state_.sign[0] = signOf(row::kR1D2D3, row::kR1D4D5);
    state_.sign[1] = signOf(row::kR2D1D2, row::kR2D3D4);
    state_.sign[2] = signOf(row::kR3D2D3, row::kR3D4D5);
}

bool Decoder::verbNounVisible(Mct t) const {
    if (!state_.verbNounFlash)
        return true;
    // 1.28 s = 109227 MCT (rounded); off for the first quarter of each period.
    const Mct period = mctOfMilliseconds(1280);
    return (t % period) >= period / 4;
}

std::string Decoder::render() const {
    const DisplayState& s = state_;
    auto lampText = [&](bool on, const char* name) {
        return on ? std::string(name) : std::string();
    };
    std::string out;
    out.append("PROG ").append(s.progText()).append("  VERB ").append(s.verbText());
    out.append("  NOUN ").append(s.nounText()).append("\n");
    for (int r = 0; r < 3; ++r) {
        out.push_back('R');
        out.push_back(static_cast<char>('1' + r));
        out.push_back(' ');
        out.append(s.regText(r)).append("\n");
    }
    std::string lamps;
    auto add = [&](const std::string& n) {
        if (n.empty())
            return;
        if (!lamps.empty())
            lamps.push_back(' ');
        lamps.append(n);
    };
    add(lampText(s.compActy, "COMP-ACTY"));
    add(lampText(s.uplinkActy, "UPLINK-ACTY"));
    add(lampText(s.tempCaution, "TEMP"));
    add(lampText(s.keyRel, "KEY-REL"));
    add(lampText(s.verbNounFlash, "FLASH"));
    add(lampText(s.oprErr, "OPR-ERR"));
    add(lampText(s.restartLamp(), "RESTART"));
    add(lampText(s.stbyLamp(), "STBY"));
    add(lampText((s.lampRow & lamp::kProg) != 0, "PROG"));
    add(lampText((s.lampRow & lamp::kTracker) != 0, "TRACKER"));
    add(lampText((s.lampRow & lamp::kGimbalLock) != 0, "GIMBAL-LOCK"));
    add(lampText((s.lampRow & lamp::kAlt) != 0, "ALT"));
    add(lampText((s.lampRow & lamp::kNoAtt) != 0, "NO-ATT"));
    add(lampText((s.lampRow & lamp::kVel) != 0, "VEL"));
    add(lampText((s.lampRow & lamp::kNoDap) != 0, "NO-DAP"));
    add(lampText((s.lampRow & lamp::kPrioDisp) != 0, "PRIO-DISP"));
    out.append("LAMPS ").append(lamps.empty() ? std::string("-") : lamps).append("\n");
    return out;
}

} // namespace lmg::agc::dsky
