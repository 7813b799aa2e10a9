// The crew-script runner. See crew_runner.hpp and docs/crew-scripts.md "Execution".
#include <lmg/tools/crew_recorder.hpp>
#include <lmg/tools/crew_runner.hpp>

#include <lmg/fixedpoint/assert.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace lmg::tools::crew {

namespace dk = agc::dsky::key;

Cs InputTiming::keysTime(const std::vector<Key>& keys) const {
    Cs t = 0;
    for (Key k : keys)
        t += k == Key::Pro ? proSlot : keySlot;
    return t;
}

std::uint16_t keyCode(Key k) {
    switch (k) {
    case Key::Verb:
        return dk::kVerb;
    case Key::Noun:
        return dk::kNoun;
    case Key::Plus:
        return dk::kPlus;
    case Key::Minus:
        return dk::kMinus;
    case Key::Entr:
        return dk::kEnter;
    case Key::Clr:
        return dk::kClear;
    case Key::Rset:
        return dk::kReset;
    case Key::KeyRel:
        return dk::kKeyRel;
    case Key::Pro:
        return 0;
    default:
        return agc::dsky::digitKey(static_cast<int>(k));
    }
}

namespace {

std::string csText(Cs t) {
    char b[32];
    std::snprintf(b, sizeof b, "T+%lld.%02lld", static_cast<long long>(t / 100),
                  static_cast<long long>(t % 100));
    return b;
}

const char* keyCodeName(std::uint16_t c) {
    switch (c) {
    case dk::kVerb:
        return "VERB";
    case dk::kNoun:
        return "NOUN";
    case dk::kPlus:
        return "+";
    case dk::kMinus:
        return "-";
    case dk::kEnter:
        return "ENTR";
    case dk::kClear:
        return "CLR";
    case dk::kReset:
        return "RSET";
    case dk::kKeyRel:
        return "KEY REL";
    case dk::k0:
        return "0";
    default:
        break;
    }
    static const char* digits[] = {"?", "1", "2", "3", "4", "5", "6", "7", "8", "9"};
    return c >= 1 && c <= 9 ? digits[c] : "?";
}

const char* lpdName(LpdDirection d) {
    switch (d) {
    case LpdDirection::Forward:
        return "FORWARD";
    case LpdDirection::Back:
        return "BACK";
    case LpdDirection::Left:
        return "LEFT";
    case LpdDirection::Right:
        return "RIGHT";
    }
    return "?";
}

const char* axisName(vehicle::AcaAxis a) {
    switch (a) {
    case vehicle::AcaAxis::Pitch:
        return "PITCH";
    case vehicle::AcaAxis::Roll:
        return "ROLL";
    case vehicle::AcaAxis::Yaw:
        return "YAW";
    }
    return "?";
}

bool matchesEvent(const Trigger& tr, const RunEvent& e) {
    switch (tr.event) {
    case Event::Ignition:
        return e.kind == RunEvent::Kind::Ignition;
    case Event::ThrottleUp:
        return e.kind == RunEvent::Kind::ThrottleUp;
    case Event::ThrottleDown:
        return e.kind == RunEvent::Kind::ThrottleDown;
    case Event::Program:
        return e.kind == RunEvent::Kind::Program && e.program == tr.program;
    case Event::Touchdown:
        return e.kind == RunEvent::Kind::Touchdown;
    case Event::Contact:
        return e.kind == RunEvent::Kind::Contact;
    case Event::Alarm:
        return e.kind == RunEvent::Kind::Alarm &&
               (tr.alarm == 0 || alarmValue(tr.alarm) == e.alarm);
    case Event::Restart:
        return e.kind == RunEvent::Kind::Restart;
    case Event::Flash:
    case Event::Display:
    case Event::AltitudeBelow:
    case Event::SpeedBelow:
    case Event::LateralSpeed:
        return false;
    }
    return false;
}

bool isCondition(const Trigger& tr) {
    return (tr.kind == Trigger::Kind::When || tr.kind == Trigger::Kind::Whenever) &&
           (tr.event == Event::Flash || tr.event == Event::Display ||
            tr.event == Event::AltitudeBelow || tr.event == Event::SpeedBelow ||
            tr.event == Event::LateralSpeed);
}

bool isEventTrigger(const Trigger& tr) {
    return (tr.kind == Trigger::Kind::When || tr.kind == Trigger::Kind::Whenever) &&
           !isCondition(tr);
}

bool conditionHolds(const Trigger& tr, const Observation& o) {
    const auto& d = o.display;
    switch (tr.event) {
    case Event::Flash:
    case Event::Display:
        if (tr.event == Event::Flash && !d.verbNounFlash)
            return false;
        if (displayedNumber(d.verb) != tr.verb || displayedNumber(d.noun) != tr.noun)
            return false;
        return !tr.r1 || r1Matches(d, *tr.r1);
    case Event::AltitudeBelow:
        if (!o.vehicle) {
            // Runner::needsVehicle() let the snapshot go: the bound decides it.
            LMG_ASSERT(o.altitudeLowerBoundFt >= tr.altitudeFt, o.altitudeLowerBoundFt,
                       tr.altitudeFt);
            return false;
        }
        return o.altitudeFt < tr.altitudeFt;
    case Event::SpeedBelow:
        return o.horizontalSpeedFps < tr.speedFps;
    case Event::LateralSpeed:
        return tr.above ? o.lateralVelocityFps > tr.speedFps : o.lateralVelocityFps < tr.speedFps;
    default:
        return false;
    }
}

vehicle::AcaAxis acaAxis(Axis a) {
    switch (a) {
    case Axis::Pitch:
        return vehicle::AcaAxis::Pitch;
    case Axis::Roll:
        return vehicle::AcaAxis::Roll;
    case Axis::Yaw:
        return vehicle::AcaAxis::Yaw;
    }
    return vehicle::AcaAxis::Pitch;
}

LpdDirection lpdDirection(Direction d) {
    switch (d) {
    case Direction::Forward:
        return LpdDirection::Forward;
    case Direction::Back:
        return LpdDirection::Back;
    case Direction::Left:
        return LpdDirection::Left;
    default:
        return LpdDirection::Right;
    }
}

} // namespace

std::string describe(const CrewInput& in) {
    std::string s = csText(in.t) + " ";
    char b[96];
    switch (in.kind) {
    case CrewInput::Kind::Key:
        std::snprintf(b, sizeof b, "KEY %02o (%s)", in.keyCode, keyCodeName(in.keyCode));
        break;
    case CrewInput::Kind::ProPress:
        std::snprintf(b, sizeof b, "PRO pressed");
        break;
    case CrewInput::Kind::ProRelease:
        std::snprintf(b, sizeof b, "PRO released");
        break;
    case CrewInput::Kind::LpdClick:
        std::snprintf(b, sizeof b, "LPD %s hold %lld cs", lpdName(in.lpd),
                      static_cast<long long>(in.hold));
        break;
    case CrewInput::Kind::AcaRate:
        std::snprintf(b, sizeof b, "ACA %s %.10g deg/s for %lld cs", axisName(in.axis), in.rateDegS,
                      static_cast<long long>(in.hold));
        break;
    case CrewInput::Kind::RodClick:
        std::snprintf(b, sizeof b, "ROD %s hold %lld cs",
                      in.rod == vehicle::RodDirection::Up ? "UP" : "DOWN",
                      static_cast<long long>(in.hold));
        break;
    case CrewInput::Kind::Mode:
        std::snprintf(b, sizeof b, "MODE %s",
                      in.mode == vehicle::PgncsMode::Auto      ? "AUTO"
                      : in.mode == vehicle::PgncsMode::AttHold ? "ATTHOLD"
                                                               : "OFF");
        break;
    case CrewInput::Kind::Throttle:
        std::snprintf(b, sizeof b, "THROTTLE %s",
                      in.throttle == vehicle::ThrottleMode::Auto ? "AUTO" : "MAN");
        break;
    }
    return s + b;
}

std::string_view runEventName(RunEvent::Kind k) {
    switch (k) {
    case RunEvent::Kind::Program:
        return "PROGRAM";
    case RunEvent::Kind::Ignition:
        return "IGNITION";
    case RunEvent::Kind::ThrottleUp:
        return "THROTTLE_UP";
    case RunEvent::Kind::ThrottleDown:
        return "THROTTLE_DOWN";
    case RunEvent::Kind::Contact:
        return "CONTACT";
    case RunEvent::Kind::Touchdown:
        return "TOUCHDOWN";
    case RunEvent::Kind::Alarm:
        return "ALARM";
    case RunEvent::Kind::Restart:
        return "RESTART";
    }
    return "?";
}

int alarmValue(int written) {
    if (written < 0)
        return -1;
    int v = 0, shift = 0;
    for (int w = written; w > 0; w /= 10, shift += 3) {
        const int d = w % 10;
        if (d > 7)
            return -1;
        v |= d << shift;
    }
    return v;
}

std::string alarmText(std::uint16_t value) {
    char b[16];
    std::snprintf(b, sizeof b, "%o", value);
    return b;
}

int displayedNumber(const std::array<char, 2>& d) {
    if (d[0] < '0' || d[0] > '9' || d[1] < '0' || d[1] > '9')
        return -1;
    return (d[0] - '0') * 10 + (d[1] - '0');
}

bool r1Matches(const agc::dsky::DisplayState& d, const std::string& pattern) {
    std::size_t i = 0;
    if (!pattern.empty() && (pattern[0] == '+' || pattern[0] == '-')) {
        if (d.sign[0] != pattern[0])
            return false;
        i = 1;
    }
    if (pattern.size() - i != 5)
        return false;
    for (std::size_t k = 0; k < 5; ++k) {
        const char p = pattern[i + k];
        const char shown = d.reg[0][k];
        if (p == 'B' || p == 'b' || p == '_') {
            if (shown != ' ')
                return false;
        } else if (p != shown) {
            return false;
        }
    }
    return true;
}

// ---- Runner ------------------------------------------------------------------------------------

Runner::Runner(ActionSink& sink, const Script& script, Recorder* recorder, InputTiming timing)
    : sink_(sink), recorder_(recorder), timing_(timing) {
    for (const Line& l : script.lines) {
        LMG_ASSERT(l.trigger.kind != Trigger::Kind::Then || !lines_.empty(), l.line);
        LineState s;
        s.line = l;
        lines_.push_back(s);
    }
    for (std::size_t i = 0; i < lines_.size(); ++i)
        if (lines_[i].line.trigger.kind == Trigger::Kind::At)
            schedule(i, lines_[i].line.trigger.time);
}

int Runner::watch(const Trigger& t) {
    quietValid_ = false;
    LMG_ASSERT(t.kind == Trigger::Kind::At || t.kind == Trigger::Kind::When,
               static_cast<int>(t.kind));
    LineState s;
    s.line.trigger = t;
    s.origin = Origin::Watch;
    lines_.push_back(s);
    watchIndex_.push_back(lines_.size() - 1);
    if (t.kind == Trigger::Kind::At)
        schedule(lines_.size() - 1, std::max(t.time, last_ + 1));
    return static_cast<int>(watchIndex_.size()) - 1;
}

std::optional<Cs> Runner::watchFired(int id) const {
    LMG_ASSERT(id >= 0 && static_cast<std::size_t>(id) < watchIndex_.size(), id);
    return lines_[watchIndex_[static_cast<std::size_t>(id)]].firedAt;
}

void Runner::act(const Action& a) {
    quietValid_ = false;
    LineState s;
    s.line.trigger.kind = Trigger::Kind::At;
    s.line.trigger.time = last_ + 1;
    s.line.action = a;
    s.origin = Origin::Person;
    lines_.push_back(s);
    schedule(lines_.size() - 1, last_ + 1);
}

void Runner::stopScript() {
    quietValid_ = false;
    if (stopped_)
        return;
    stopped_ = true;
    for (LineState& l : lines_)
        if (l.origin == Origin::Script)
            l.armed = false;
    ++disarmed_;
    std::erase_if(firings_,
                  [this](const Firing& f) { return lines_[f.index].origin == Origin::Script; });
    if (commander_) {
        Action off;
        off.kind = Action::Kind::CommanderOff;
        act(off);
    }
}

std::optional<SiteOffset> Runner::commanderSite() const {
    if (!commander_)
        return std::nullopt;
    return commander_->params().site;
}

void Runner::rebuildNeeds() const {
    needs_ = {};
    needs_.lines = lines_.size();
    needs_.disarmed = disarmed_;
    for (const LineState& l : lines_) {
        // A line no longer armed never occurs again: its condition is not looked at.
        if (!l.armed || !isCondition(l.line.trigger))
            continue;
        switch (l.line.trigger.event) {
        case Event::AltitudeBelow:
            needs_.altitude = true;
            needs_.maxAltitudeFt = std::max(needs_.maxAltitudeFt, l.line.trigger.altitudeFt);
            break;
        case Event::SpeedBelow:
        case Event::LateralSpeed:
            needs_.always = true;
            break;
        default:
            break;
        }
    }
}

bool Runner::idle() const {
    return firings_.empty() && keyboard_.queue.empty() && stick_.queue.empty() &&
           rod_.queue.empty() && timed_.empty();
}

void Runner::notify(const RunEvent& e) {
    quietValid_ = false;
    LMG_ASSERT(e.t >= last_, e.t, last_); // an event is notified before the step after it
    events_.push_back(e);
}

void Runner::schedule(std::size_t index, Cs due) { firings_.push_back({due, index, seq_++}); }

void Runner::occur(std::size_t index, Cs when) {
    LineState& l = lines_[index];
    if (!l.armed)
        return;
    ++l.occurrences;
    const Trigger& tr = l.line.trigger;
    if (tr.kind == Trigger::Kind::Whenever) {
        schedule(index, when + tr.delay);
    } else if (l.occurrences == tr.occurrence) {
        schedule(index, when + tr.delay);
        l.armed = false;
        ++disarmed_;
    }
}

void Runner::step(const Observation& obs) {
    quietValid_ = false;
    const Cs t = obs.t;
    LMG_ASSERT(last_ < 0 || t == last_ + 1, t, last_);
    last_ = t;

    // 1. Events, in the order they were notified.
    for (const RunEvent& e : events_) {
        LMG_ASSERT(e.t <= t, e.t, t);
        for (std::size_t i = 0; i < lines_.size(); ++i)
            if (isEventTrigger(lines_[i].line.trigger) && matchesEvent(lines_[i].line.trigger, e))
                occur(i, e.t);
    }
    events_.clear();

    // 2. Display and altitude conditions: an occurrence is the condition becoming true. A
    //    display condition already judged on the same display (the lines there at the last step)
    //    keeps its value: it cannot become true.
    const bool sameDisplay = haveDisplay_ && displayUnchanged(obs.display);
    for (; conditionScanned_ < lines_.size(); ++conditionScanned_)
        if (isCondition(lines_[conditionScanned_].line.trigger))
            conditionLines_.push_back(conditionScanned_);
    bool disarmedSeen = false;
    altitudeTrue_ = false;
    for (const std::size_t i : conditionLines_) {
        LineState& l = lines_[i];
        if (!l.armed) {
            // Never occurs again (lines are not re-armed) and its last value is never read:
            // dropped from the list below.
            disarmedSeen = true;
            continue;
        }
        if (sameDisplay && i < judgedLines_ &&
            (l.line.trigger.event == Event::Flash || l.line.trigger.event == Event::Display))
            continue;
        const bool now = conditionHolds(l.line.trigger, obs);
        if (now && !l.lastCondition)
            occur(i, t);
        l.lastCondition = now;
        if (now && l.armed && l.line.trigger.event == Event::AltitudeBelow)
            altitudeTrue_ = true;
    }
    if (disarmedSeen)
        std::erase_if(conditionLines_, [this](std::size_t i) { return !lines_[i].armed; });

    lastDisplay_ = obs.display;
    haveDisplay_ = true;
    judgedLines_ = lines_.size();

    // 3. Everything due fires, lowest line first (script lines, then watches and people's
    //    inputs in the order they came); a THEN +0 fires in the same step.
    for (;;) {
        auto best = firings_.end();
        for (auto it = firings_.begin(); it != firings_.end(); ++it) {
            if (it->due > t)
                continue;
            if (best == firings_.end() || it->index < best->index ||
                (it->index == best->index && it->seq < best->seq))
                best = it;
        }
        if (best == firings_.end())
            break;
        const std::size_t index = best->index;
        firings_.erase(best);
        fire(index, t);
    }

    // 4. The commander looks when he is not busy with a correction; the P66 pilot every look.
    if (commander_)
        runCommander(obs);
    if (hover_)
        runHover(obs);

    // 5. The inputs due now, in the order they were scheduled.
    std::vector<Queued> out;
    auto serve = [&](Device& d) {
        if (d.queue.empty() || std::max(d.queue.front().requested, d.freeAt) > t)
            return;
        Queued q = d.queue.front();
        d.queue.pop_front();
        q.input.t = t;
        switch (q.input.kind) {
        case CrewInput::Kind::ProPress: {
            d.freeAt = t + timing_.proSlot;
            CrewInput rel;
            rel.kind = CrewInput::Kind::ProRelease;
            timed(t + timing_.proHold, rel);
            break;
        }
        case CrewInput::Kind::Key:
            d.freeAt = t + timing_.keySlot;
            break;
        case CrewInput::Kind::LpdClick:
            d.freeAt = t + timing_.lpdSlot;
            if (q.commander)
                ++commanderClicks_;
            else if (q.input.kind == CrewInput::Kind::LpdClick)
                ++otherLpdClicks_;
            if (q.commander && commander_)
                commanderBusyUntil_ = t + commander_->params().settle;
            break;
        case CrewInput::Kind::RodClick:
            d.freeAt = t + timing_.rodSlot;
            break;
        default:
            break;
        }
        out.push_back(q);
    };
    serve(keyboard_);
    serve(stick_);
    serve(rod_);
    for (auto it = timed_.begin(); it != timed_.end();) {
        if (it->requested <= t) {
            Queued q = *it;
            q.input.t = t;
            out.push_back(q);
            it = timed_.erase(it);
        } else {
            ++it;
        }
    }
    std::sort(out.begin(), out.end(),
              [](const Queued& a, const Queued& b) { return a.seq < b.seq; });
    for (const Queued& q : out)
        sink_.apply(q.input);
}

void Runner::refreshQuiet() const {
    quietValid_ = true;
    quietUntil_ = 0;
    // Every condition line judged at the last step: on the same display the display conditions
    // keep their values; the altitude conditions are false (the bound decides them, the Driver
    // asking only when needsVehicle() is false) and were false; no speed condition (it needs the
    // vehicle); no commander (he watches at every step).
    if (!haveDisplay_ || judgedLines_ != lines_.size() || conditionScanned_ != lines_.size() ||
        altitudeTrue_ || vehicleNeeds().always || commander_)
        return;
    // Until the first firing, input or HOVER look is due.
    Cs until = std::numeric_limits<Cs>::max();
    for (const Firing& f : firings_)
        until = std::min(until, f.due);
    if (hover_)
        until = std::min(until, hoverNext_);
    for (const Device* dev : {&keyboard_, &stick_, &rod_})
        if (!dev->queue.empty())
            until = std::min(until, std::max(dev->queue.front().requested, dev->freeAt));
    for (const Queued& q : timed_)
        until = std::min(until, q.requested);
    quietUntil_ = until;
}

void Runner::fire(std::size_t index, Cs t) {
    LineState& l = lines_[index];
    l.firedAt = t;
    if (l.origin == Origin::Watch)
        return;
    const Action a = l.line.action;
    if (recorder_)
        recorder_->record(t, a);
    execute(a, t);
    if (l.origin == Origin::Script && !stopped_ && index + 1 < lines_.size() &&
        lines_[index + 1].origin == Origin::Script &&
        lines_[index + 1].line.trigger.kind == Trigger::Kind::Then)
        schedule(index + 1, t + lines_[index + 1].line.trigger.delay);
}

void Runner::enqueue(Device& d, Cs requested, const CrewInput& in, bool commander) {
    d.queue.push_back({requested, seq_++, in, commander});
}

void Runner::timed(Cs at, const CrewInput& in) { timed_.push_back({at, seq_++, in, false}); }

void Runner::execute(const Action& a, Cs t) {
    CrewInput in;
    switch (a.kind) {
    case Action::Kind::Keys:
        for (Key k : a.keys) {
            CrewInput kin;
            if (k == Key::Pro) {
                kin.kind = CrewInput::Kind::ProPress;
            } else {
                kin.kind = CrewInput::Kind::Key;
                kin.keyCode = keyCode(k);
            }
            enqueue(keyboard_, t, kin);
        }
        break;
    case Action::Kind::N69: {
        // V25 N69 E, then R1-R3 (Z, Y, X) as signed whole feet, each with ENTR.
        Action keys;
        keys.kind = Action::Kind::Keys;
        keys.keys = {Key::Verb, Key::D2, Key::D5, Key::Noun, Key::D6, Key::D9, Key::Entr};
        for (double v : a.n69Ft) {
            const long ft = std::lround(v);
            keys.keys.push_back(ft < 0 ? Key::Minus : Key::Plus);
            long m = std::labs(ft);
            LMG_ASSERT(m <= 99999, m);
            Key digits[5];
            for (int i = 4; i >= 0; --i, m /= 10)
                digits[i] = static_cast<Key>(m % 10);
            keys.keys.insert(keys.keys.end(), digits, digits + 5);
            keys.keys.push_back(Key::Entr);
        }
        execute(keys, t);
        break;
    }
    case Action::Kind::Lpd:
        in.kind = CrewInput::Kind::LpdClick;
        in.lpd = lpdDirection(a.direction);
        in.hold = timing_.lpdHold;
        for (int i = 0; i < a.count; ++i)
            enqueue(stick_, t + i * a.every, in);
        break;
    case Action::Kind::Rod:
        in.kind = CrewInput::Kind::RodClick;
        in.rod =
            a.direction == Direction::Up ? vehicle::RodDirection::Up : vehicle::RodDirection::Down;
        in.hold = timing_.rodHold;
        for (int i = 0; i < a.count; ++i)
            enqueue(rod_, t + i * a.every, in);
        break;
    case Action::Kind::Aca:
        in.kind = CrewInput::Kind::AcaRate;
        in.axis = acaAxis(a.axis);
        in.rateDegS = a.rateDegS;
        in.hold = a.duration;
        timed(t, in);
        break;
    case Action::Kind::ModeAuto:
    case Action::Kind::ModeAttHold:
        in.kind = CrewInput::Kind::Mode;
        in.mode = a.kind == Action::Kind::ModeAuto ? vehicle::PgncsMode::Auto
                                                   : vehicle::PgncsMode::AttHold;
        timed(t, in);
        break;
    case Action::Kind::ThrottleAuto:
    case Action::Kind::ThrottleMan:
        in.kind = CrewInput::Kind::Throttle;
        in.throttle = a.kind == Action::Kind::ThrottleAuto ? vehicle::ThrottleMode::Auto
                                                           : vehicle::ThrottleMode::Manual;
        timed(t, in);
        break;
    case Action::Kind::Commander: {
        dropCommanderClicks();
        CommanderParams p;
        p.site = {a.siteDownrangeFt, a.siteCrossrangeFt};
        p.azThresholdDeg = a.azThresholdDeg;
        p.elThresholdDeg = a.elThresholdDeg;
        p.reaction = a.reaction;
        commander_.emplace(p);
        commanderBusyUntil_ = t;
        break;
    }
    case Action::Kind::CommanderOff:
        dropCommanderClicks();
        commander_.reset();
        break;
    case Action::Kind::Hover:
        hover_ = true;
        hoverNext_ = t;
        hoverRodNext_ = t;
        break;
    case Action::Kind::HoverOff:
        hover_ = false;
        break;
    }
}

void Runner::dropCommanderClicks() {
    std::erase_if(stick_.queue, [](const Queued& q) { return q.commander; });
}

void Runner::runCommander(const Observation& obs) {
    const Cs t = obs.t;
    if (!obs.commanderLos_B)
        return;
    commander_->watch(t, *obs.commanderLos_B);
    // Redesignation is over once N64 shows TREDES 0 or the program has gone past P64: he makes
    // none of the clicks he still meant to (REDESIG would not use them).
    const std::optional<LpdReading> r = readN64(obs.display);
    const std::string prog = obs.display.progText();
    if ((r && r->tredesS == 0) || prog == "65" || prog == "66" || prog == "67" || prog == "68") {
        dropCommanderClicks();
        return;
    }
    if (t < commanderBusyUntil_)
        return;
    for (const Queued& q : stick_.queue)
        if (q.commander)
            return; // still clicking: judge again once the clicks are out and settled
    std::optional<CommanderDecision> d = commander_->look(t, obs.display, *obs.commanderLos_B);
    if (!d)
        return;
    decisions_.push_back(*d);
    if (!d->acts())
        return;
    const CommanderParams& p = commander_->params();
    Cs at = t + p.reaction;
    auto clicks = [&](int n, LpdDirection dir) {
        CrewInput in;
        in.kind = CrewInput::Kind::LpdClick;
        in.lpd = dir;
        in.hold = timing_.lpdHold;
        for (int i = 0; i < n; ++i) {
            enqueue(stick_, at, in, true);
            at += std::max(p.clickSpacing, timing_.lpdSlot);
        }
    };
    // Azimuth first, then elevation (Figure 3 order: the azimuth error is the trusted one).
    clicks(std::abs(d->rightClicks), d->rightClicks > 0 ? LpdDirection::Right : LpdDirection::Left);
    clicks(std::abs(d->forwardClicks),
           d->forwardClicks > 0 ? LpdDirection::Forward : LpdDirection::Back);
    commander_->azimuthClicks += std::abs(d->rightClicks);
    commander_->elevationClicks += std::abs(d->forwardClicks);
}

} // namespace lmg::tools::crew

namespace lmg::tools::crew {

/// HOVER, the P66 pilot (docs/crew-scripts.md): each look (every kHoverLook) he reads the
/// cross-pointers (forward and lateral velocity), the FDAI (pitch, bank) and where the designated
/// site is out of the window, and flies there by attitude as a P66 commander does: a wanted
/// velocity toward the site on a braking curve, the acceleration that gets it in kHoverTauV, the
/// tilt that gives that acceleration (within kHoverMaxTilt), and an ACA rate command that brings
/// the attitude there by his next look.
void Runner::runHover(const Observation& obs) {
    constexpr Cs kHoverLook = 50;          // a look every 0.5 s, the rate command held until the next
    constexpr double kG = 5.3155;          // lunar gravity at the surface [ft/s^2]
    constexpr double kBrake = 1.2;         // the braking curve's deceleration [ft/s^2]
    constexpr double kTauP = 10.0;         // [s] near the site: the wanted speed is distance / kTauP
    constexpr double kVMax = 20.0;         // [ft/s] he never wants to go faster than this
    constexpr double kHoverTauV = 4.0;     // [s] time to reach the wanted velocity
    constexpr double kHoverMaxTilt = 20.0; // [deg]
    constexpr double kMaxRate = 5.0;       // [deg/s] ACA rate command limit
    constexpr double kDeg = 57.29577951308232;
    const Cs t = obs.t;
    if (t < hoverNext_)
        return;
    hoverNext_ = t + kHoverLook;
    auto axis = [&](double d, double v, double tiltNow, bool pitch) {
        const double s = d < 0 ? -1.0 : 1.0;
        const double vWant = s * std::min({kVMax, std::sqrt(2 * kBrake * std::abs(d)), std::abs(d) / kTauP});
        const double aWant = (vWant - v) / kHoverTauV;
        // pitch + (tilted back) accelerates backward: a = -g tan(pitch); bank +: a = g tan(bank).
        double tilt = std::atan((pitch ? -aWant : aWant) / kG) * kDeg;
        tilt = std::clamp(tilt, -kHoverMaxTilt, kHoverMaxTilt);
        const double rate = std::clamp((tilt - tiltNow) / (static_cast<double>(kHoverLook) / 100.0), -kMaxRate, kMaxRate);
        if (std::abs(rate) < 0.05)
            return;
        CrewInput in;
        in.kind = CrewInput::Kind::AcaRate;
        in.axis = pitch ? vehicle::AcaAxis::Pitch : vehicle::AcaAxis::Roll;
        in.rateDegS = std::round(rate * 100.0) / 100.0;
        in.hold = kHoverLook;
        timed(t, in);
    };
    axis(obs.siteAheadFt, obs.forwardVelocityFps, obs.pitchDeg, true);
    axis(obs.siteRightFt, obs.lateralVelocityFps, obs.bankDeg, false);
    // The rate of descent: a ROD click (1 ft/s in P66) whenever the tape is more than 0.7 ft/s
    // from the 3 ft/s he wants, no sooner than 1.5 s after the last (RODCOMP's TAUROD is 1.5 s).
    constexpr double kWantRate = -3.0, kRateBand = 0.7;
    constexpr Cs kRodLook = 150;
    if (t >= hoverRodNext_ && rod_.queue.empty()) {
        const double err = obs.altitudeRateFps - kWantRate;
        if (std::abs(err) > kRateBand) {
            CrewInput in;
            in.kind = CrewInput::Kind::RodClick;
            in.rod = err < 0 ? vehicle::RodDirection::Up : vehicle::RodDirection::Down;
            in.hold = timing_.rodHold;
            enqueue(rod_, t, in);
            hoverRodNext_ = t + kRodLook;
        }
    }
}

} // namespace lmg::tools::crew
