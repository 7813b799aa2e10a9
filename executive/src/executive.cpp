// The Executive, Waitlist, T4RUPT display output, alarms and restarts. See executive.hpp.
#include <lmg/executive/executive.hpp>

#include <lmg/executive/costs.hpp>
#include <lmg/fixedpoint/assert.hpp>

#include <algorithm>

namespace lmg::exec {

namespace {

using agc::Interrupt;
using agc::Timer;
using fixedpoint::Word;
namespace chan = agc::chan;

constexpr std::int32_t kMaxDelay = 16250; //!< WAITLIST: 1 <= C(A) <= 16250D
constexpr Mct kTimerOverflow = 040000;
constexpr std::uint16_t kBit15 = 040000;
constexpr std::int32_t kLow9 = 0777;

/// LONGCALL's LONGCYCL/GETCADR: waits in chunks of BIT14 (8192 cs), then runs the task.
class LongCallTask final : public Task {
  public:
    LongCallTask(std::int64_t remaining, TaskPtr target, bool get)
        : remaining_(remaining), target_(std::move(target)), get_(get) {}
    TaskStep step(Executive& x) override {
        if (get_)
            return target_->step(x); // GETCADR: DXCH LONGCADR, DTCB
        // LONGCYCL: DCS DPBIT14, DAS LONGTIME, the sign tests, then WAITLIST.
        constexpr Mct kLongcycl = 20;
        if (remaining_ > 8192) {
            remaining_ -= 8192;
            return TaskStep::delay(kLongcycl, 8192);
        }
        get_ = true;
        return TaskStep::delay(kLongcycl, static_cast<std::int32_t>(remaining_));
    }
    std::string_view name() const override { return get_ ? target_->name() : "LONGCYCL"; }
    std::string_view phaseName() const override {
        return get_ ? target_->phaseName() : std::string_view{};
    }
    WakeKey key() const override { return target_->key(); }

  private:
    std::int64_t remaining_;
    TaskPtr target_;
    bool get_;
};

} // namespace

// ---- construction and start-up ------------------------------------------------------------------

Executive::Executive(agc::Machine& machine) : machine_(machine) {
    monitors_[0] = [](Executive&) { return cost::kRcsmonit; };
    monitors_[1] = [](Executive&) { return cost::kRrautchk; };
    monitors_[2] = [](Executive&) { return cost::kImumon; };
    monitors_[3] = [](Executive&) { return cost::kDapt4s; };
    machine_.attach(this);
    clearLists();
}

Executive::~Executive() { machine_.attach(nullptr); }

void Executive::freshStart() {
    if (inStep_ || inIsr_) {
        // From inside a step: takes effect when it returns (the job's own core set is cleared).
        restartRequested_ = true;
        restartKind_ = RestartKind::Fresh;
        return;
    }
    (void)performRestart(RestartKind::Fresh);
    machine_.preemptForeground(true);
}

void Executive::clearLists() {
    for (CoreSet& c : cores_)
        c = CoreSet{};
    vacUsed_.fill(false);
    newJob_ = 0;
    idle_ = true;
    stepValid_ = false;
    overhead_ = 0;
    // STARTSB2: LST1 = NEG1/2 (8192 cs apart), LST2 = ENDTASK; STARTSB1: TIME3 = POSMAX.
    t3_ = T3State::Idle;
    t3Task_.reset();
    ruptagn_ = false;
    const Mct tick = machine_.time3Ticks();
    for (int i = 0; i < kTaskSlots; ++i)
        list_[static_cast<std::size_t>(i)] =
            Slot{tick + 1 + static_cast<Mct>(i) * kEndTaskInterval, nullptr, false};
    machine_.writeTimer(Timer::Time3, Word(037777));
    // STARTSB1: TIME4 = POSMAX - 2, TIME5 = POSMAX - 3; TIME6 disabled (WAND CHAN13 with POSMAX).
    machine_.writeTimer(Timer::Time4, Word(037775));
    machine_.writeTimer(Timer::Time5, Word(037774));
    machine_.andChannel(chan::kChan13, static_cast<std::uint16_t>(~agc::ch13::kEnableT6));
    // T4RUPT: DSRUPTSW = -0 (its bit 14 and IMODES33 are reset by the DSKY driver's restart).
    dsruptCount_ = -1;
    quickLeft_ = 0;
}

// ---- events -------------------------------------------------------------------------------------

void Executive::emit(EventKind kind, std::string_view name, std::string_view phase,
                     std::uint32_t value, std::int32_t arg) {
    if (trace_)
        trace_->record(Event{machine_.now(), kind, name, phase, value, arg});
}

void Executive::emitJob(EventKind kind, const CoreSet& cs, std::uint32_t value, std::int32_t arg) {
    if (trace_ && cs.job)
        emit(kind, cs.job->name(), cs.job->phaseName(), value, arg);
}

void Executive::noteUsage() {
    stats_.maxCoreSets = std::max(stats_.maxCoreSets, coreSetsInUse());
    stats_.maxVacAreas = std::max(stats_.maxVacAreas, vacAreasInUse());
    stats_.maxTasks = std::max(stats_.maxTasks, tasksPending());
}

// ---- jobs ---------------------------------------------------------------------------------------

bool Executive::novac(Priority p, JobPtr job) { return makeJob(p, std::move(job), false); }
bool Executive::findvac(Priority p, JobPtr job) { return makeJob(p, std::move(job), true); }

bool Executive::makeJob(Priority p, JobPtr job, bool vac) {
    if (restartRequested_)
        return false;
    LMG_ASSERT(job != nullptr, "a job request needs a job");
    LMG_ASSERT(p.value() >= 1 && p.value() <= 037, "priority out of range", p.value());
    Mct c = cost::kNovac;
    int v = -1;
    if (vac) {
        c += cost::kFindvac;
        for (int i = 0; i < kVacAreas && v < 0; ++i) {
            if (!vacUsed_[static_cast<std::size_t>(i)])
                v = i;
            else
                c += cost::kFindvacPerVac;
        }
        if (v < 0) {
            callCost_ += c;
            bailout(01201); // NO VAC AREAS
            return false;
        }
    }
    int slot = -1;
    for (int i = 0; i < kCoreSets && slot < 0; ++i) {
        if (!cores_[static_cast<std::size_t>(i)].used)
            slot = i;
        else
            c += cost::kNovacPerCoreSet;
    }
    callCost_ += c;
    if (slot < 0) {
        bailout(01202); // NO CORE SETS AVAILABLE
        return false;
    }
    if (v >= 0)
        vacUsed_[static_cast<std::size_t>(v)] = true;
    CoreSet& cs = cores_[static_cast<std::size_t>(slot)];
    cs = CoreSet{};
    cs.job = std::move(job);
    cs.used = true;
    cs.vac = v;
    cs.word = static_cast<std::int32_t>(
        p.word() | (v >= 0 ? kVacAddress[static_cast<std::size_t>(v)] : kNovacAddress));
    ++stats_.jobsCreated;
    emitJob(EventKind::JobCreate, cs, static_cast<std::uint32_t>(cs.word), slot);
    noteUsage();
    if (slot == 0) {
        // SPECTEST: core set 0 was free, so the new job is already in position, unless a switch
        // to a higher job is pending (SETLOC compares with that one).
        if (newJob_ > 0 && cs.word > cores_[static_cast<std::size_t>(newJob_)].word)
            newJob_ = 0;
    } else {
        setNewJobFrom(slot);
    }
    if (!inStep_ && !inIsr_)
        machine_.kickIdle();
    return true;
}

void Executive::setNewJobFrom(int slot) {
    // SETLOC: INDEX NEWJOB, CS PRIORITY, AD NEWPRIO, BZMF: the new job switches in only if it
    // outranks the running job (or the job a switch is already pending to). A free core set 0
    // reads as -0 and a sleeping job's PRIORITY is negative, so any new job outranks them.
    const CoreSet& ref = cores_[static_cast<std::size_t>(newJob_ > 0 ? newJob_ : 0)];
    const std::int32_t refWord = ref.used ? ref.word : 0;
    if (cores_[static_cast<std::size_t>(slot)].word > refWord)
        newJob_ = slot;
}

int Executive::ejscan(std::int32_t above) const {
    // EJSCAN: the highest active priority among core sets 1-7; the first one wins a tie.
    int best = 0;
    std::int32_t bestWord = above;
    for (int i = 1; i < kCoreSets; ++i) {
        const CoreSet& c = cores_[static_cast<std::size_t>(i)];
        if (c.used && c.word > bestWord) {
            best = i;
            bestWord = c.word;
        }
    }
    return best;
}

void Executive::chanjob(int k) {
    // CHANJOB: core set k and core set 0 change places.
    std::swap(cores_[0], cores_[static_cast<std::size_t>(k)]);
    newJob_ = 0;
    overhead_ += cost::kChanjob;
    ++stats_.jobSwitches;
    const CoreSet& out = cores_[static_cast<std::size_t>(k)];
    if (out.used && out.word > 0)
        emitJob(EventKind::JobYield, out, static_cast<std::uint32_t>(out.word), k);
}

bool Executive::jobWake(WakeKey key) {
    if (restartRequested_)
        return false;
    Mct c = cost::kJobWake;
    int found = -1;
    for (int i = 0; i < kCoreSets && found < 0; ++i) {
        c += cost::kJobWakePerCoreSet;
        const CoreSet& cs = cores_[static_cast<std::size_t>(i)];
        if (cs.used && cs.word < 0 && cs.wake == key)
            found = i;
    }
    callCost_ += c;
    if (found < 0)
        return false;
    CoreSet& cs = cores_[static_cast<std::size_t>(found)];
    cs.word = -cs.word;
    emitJob(EventKind::JobWake, cs, static_cast<std::uint32_t>(cs.word),
            static_cast<std::int32_t>(key));
    if (found == 0) {
        if (newJob_ > 0 && cs.word > cores_[static_cast<std::size_t>(newJob_)].word)
            newJob_ = 0;
    } else {
        setNewJobFrom(found);
    }
    if (!inStep_ && !inIsr_)
        machine_.kickIdle();
    return true;
}

const Job* Executive::runningJob() const {
    const CoreSet& c = cores_[0];
    return !idle_ && c.used && c.word > 0 ? c.job.get() : nullptr;
}

Priority Executive::runningPriority() const {
    const CoreSet& c = cores_[0];
    LMG_ASSERT(c.used && c.word > 0, "no job is running", c.used, c.word);
    return Priority(static_cast<unsigned>(c.word) >> 9 & 037);
}

int Executive::coreSetsInUse() const {
    return static_cast<int>(
        std::count_if(cores_.begin(), cores_.end(), [](const CoreSet& c) { return c.used; }));
}

int Executive::vacAreasInUse() const {
    return static_cast<int>(std::count(vacUsed_.begin(), vacUsed_.end(), true));
}

int Executive::jobCount(std::string_view name) const {
    return static_cast<int>(std::count_if(cores_.begin(), cores_.end(), [name](const CoreSet& c) {
        return c.used && c.job->name() == name;
    }));
}

// ---- the processor ------------------------------------------------------------------------------

void Executive::account(std::string_view name, Mct mct) {
    if (mct == 0) return;
    const std::size_t n = name.size();
    const std::size_t h = n == 0 ? 0
                                 : n * 31 + static_cast<unsigned char>(name[0]) * 7 +
                                       static_cast<unsigned char>(name[n > 1 ? 1 : 0]) * 3 +
                                       static_cast<unsigned char>(name[n - 1]);
    AccountCache& c = accountCache_[h % accountCache_.size()];
    if (c.value == nullptr || c.name != name) {
        auto it = profile_.find(name);
        if (it == profile_.end()) it = profile_.emplace(std::string(name), 0).first;
        c = {it->first, &it->second};
    }
    *c.value += mct;
}

void Executive::account(Mct*& slot, std::string_view name, Mct mct) {
    if (mct == 0) return;
    if (slot == nullptr) {
        auto it = profile_.find(name);
        if (it == profile_.end()) it = profile_.emplace(std::string(name), 0).first;
        slot = &it->second;
    }
    *slot += mct;
}

agc::ForegroundSegment Executive::foregroundNext() {
    if (restartRequested_) {
        const Mct r = performRestart(restartKind_);
        if (profiling_) account("RESTART", r);
        return {r, true, false};
    }
    Mct pre = overhead_;
    overhead_ = 0;
    bool switched = false;
    if (newJob_ > 0) {
        switched = true;
        // A CHANG point with NEWJOB set (or DUMMYJOB's NUCHANG2).
        const bool wasIdle = idle_;
        chanjob(newJob_);
        pre += overhead_ + (wasIdle ? cost::kNudirect : cost::kChang);
        overhead_ = 0;
        if (wasIdle)
            machine_.orChannel(chan::kDsalmout, agc::ch11::kCompActy);
        idle_ = false;
    } else if (cores_[0].used && cores_[0].word > 0) {
        if (idle_) {
            // NUDIRECT: a job was put straight into core set 0 while idling.
            idle_ = false;
            pre += cost::kNudirect;
            machine_.orChannel(chan::kDsalmout, agc::ch11::kCompActy);
        }
    } else {
        // DUMMYJOB: nothing is ready.
        if (!idle_) {
            idle_ = true;
            machine_.andChannel(chan::kDsalmout, static_cast<std::uint16_t>(~agc::ch11::kCompActy));
            pre += cost::kDummyJob;
            emit(EventKind::Idle, {}, {}, 0, 0);
        }
        if (profiling_) account(execAccount_, "EXEC", pre);
        if (pre > 0)
            return {pre, true, false};
        return {0, false, true};
    }
    CoreSet& c = cores_[0];
    if (!c.started) {
        c.started = true;
        emitJob(EventKind::JobStart, c, static_cast<std::uint32_t>(c.word), 0);
    } else if (switched) {
        emitJob(EventKind::JobResume, c, static_cast<std::uint32_t>(c.word), 0);
    }
    callCost_ = 0;
    inStep_ = true;
    const Step s = c.job->step(*this);
    inStep_ = false;
    if (profiling_) {
        account(execAccount_, "EXEC", pre);
        account(c.job->name(), s.cost + callCost_);
    }
    if (restartRequested_) {
        const Mct r = performRestart(restartKind_);
        if (profiling_) account("RESTART", r);
        return {pre + s.cost + callCost_ + r, true, false};
    }
    step_ = s;
    stepValid_ = true;
    return {pre + s.cost + callCost_, s.inhibit, false};
}

void Executive::foregroundDone() {
    if (!stepValid_)
        return;
    stepValid_ = false;
    CoreSet& c = cores_[0];
    auto scanCost = [this] {
        Mct n = 0;
        for (int i = 1; i < kCoreSets; ++i)
            if (cores_[static_cast<std::size_t>(i)].used &&
                cores_[static_cast<std::size_t>(i)].word > 0)
                ++n;
        return cost::kEjscan + n * cost::kEjscanPerJob;
    };
    switch (step_.kind) {
    case Step::Kind::Chang:
        return;
    case Step::Kind::End:
        // ENDOFJOB: release the core set and VAC area, then EJSCAN.
        emitJob(EventKind::JobEnd, c, static_cast<std::uint32_t>(c.word), 0);
        ++stats_.jobsEnded;
        if (c.vac >= 0)
            vacUsed_[static_cast<std::size_t>(c.vac)] = false;
        c = CoreSet{};
        overhead_ += cost::kEndOfJob + scanCost();
        newJob_ = ejscan(0);
        return;
    case Step::Kind::Sleep:
        // JOBSLEEP: a negative PRIORITY shows the job asleep; LOC keeps the wake address.
        c.word = -c.word;
        c.wake = step_.key;
        emitJob(EventKind::JobSleep, c, static_cast<std::uint32_t>(-c.word),
                static_cast<std::int32_t>(step_.key));
        overhead_ += cost::kJobSleep + scanCost();
        newJob_ = ejscan(0);
        return;
    case Step::Kind::PrioChange:
        // PRIOCHNG: keep the VAC bits, scan for anything now higher.
        c.word = (c.word & kLow9) | step_.priority.word();
        emitJob(EventKind::JobPriority, c, static_cast<std::uint32_t>(c.word), 0);
        overhead_ += cost::kPrioChng + scanCost();
        newJob_ = ejscan(c.word);
        return;
    }
}

Mct Executive::interruptBegin(Interrupt which) {
    inIsr_ = true;
    callCost_ = 0;
    jask_ = 0;
    emit(EventKind::Interrupt, agc::interruptName(which), {},
         static_cast<std::uint32_t>(agc::index(which)), 0);
    switch (which) {
    case Interrupt::T3:
        t3_ = T3State::Task;
        if (profiling_) account(t3Account_, "T3RUPT", cost::kRupt + cost::kLeadIn + cost::kT3Dispatch);
        return cost::kRupt + cost::kLeadIn + cost::kT3Dispatch + dispatchTask();
    case Interrupt::T4: {
        const Mct c = t4Rupt();
        if (profiling_) account(t4Account_, "T4RUPT", c);
        return c;
    }
    default: {
        Mct c = cost::kRupt + cost::kLeadIn + cost::kResume;
        const InterruptBody& body = handlers_[agc::index(which)];
        if (body)
            c += body(*this);
        if (profiling_) account(interruptAccount_[agc::index(which)], agc::interruptName(which), c + callCost_);
        return c + callCost_;
    }
    }
}

void Executive::jask(Mct mct) {
    LMG_ASSERT(inIsr_, mct);
    jask_ += mct;
}

agc::InterruptChunk Executive::interruptContinue(Interrupt which) {
    auto finish = [this, which] {
        inIsr_ = false;
        agc::InterruptChunk done;
        done.done = true;
        done.jask = jask_;
        if (profiling_) account(interruptAccount_[agc::index(which)], agc::interruptName(which), jask_);
        jask_ = 0;
        // BAILOUT under interrupt: WHIMPER RESUMEs into ENEMA with interrupts inhibited.
        done.abandonForeground = restartRequested_;
        return done;
    };
    if (which != Interrupt::T3)
        return finish();
    if (t3_ == T3State::Task) {
        callCost_ = 0;
        if (restartRequested_) {
            t3Task_.reset();
            t3_ = T3State::Idle;
            return finish();
        }
        if (t3Task_ && t3Step_.kind == TaskStep::Kind::Delay) {
            // FIXDELAY/VARDELAY: the same task again after the delay, then TASKOVER.
            emit(EventKind::TaskDelay, t3Task_->name(), t3Task_->phaseName(), 0, t3Step_.delayCs);
            (void)waitlist(t3Step_.delayCs, std::move(t3Task_));
            if (restartRequested_) {
                t3_ = T3State::Idle;
                return finish();
            }
        } else if (t3Task_) {
            emit(EventKind::TaskEnd, t3Task_->name(), t3Task_->phaseName(), 0, 0);
        }
        t3Task_.reset();
        if (ruptagn_) {
            // TASKOVER with RUPTAGN = +1: the next task was due too; dispatch it now.
            const Mct over = callCost_ + cost::kTaskOver + 7 + cost::kT3Dispatch;
            if (profiling_) account(t3Account_, "T3RUPT", over);
            const Mct c = over + dispatchTask();
            return {false, c, false};
        }
        t3_ = T3State::Resume;
        if (profiling_) account(t3Account_, "T3RUPT", callCost_ + cost::kTaskOver + cost::kResume);
        return {false, callCost_ + cost::kTaskOver + cost::kResume, false};
    }
    t3_ = T3State::Idle;
    return finish();
}

void Executive::gojam() {
    inIsr_ = false;
    jask_ = 0;
    inStep_ = false;
    restartRequested_ = true;
    restartKind_ = RestartKind::Hardware;
}

// ---- waitlist -----------------------------------------------------------------------------------

bool Executive::waitlist(std::int32_t dtCs, TaskPtr task) {
    if (restartRequested_)
        return false;
    LMG_ASSERT(task != nullptr, "a waitlist call needs a task");
    callCost_ += cost::kWaitlist;
    if (dtCs <= 0) {
        poodoo(01204); // WAITP00H: delta time zero or negative
        return false;
    }
    LMG_ASSERT(dtCs <= kMaxDelay, "WAITLIST delta time above 16250 cs", dtCs);
    return insertTask(machine_.time3Ticks() + static_cast<Mct>(dtCs), std::move(task), dtCs);
}

bool Executive::insertTask(Mct due, TaskPtr task, std::int32_t dtForTrace) {
    // WTLST5: a task due at the same time as one already listed goes after it.
    int pos = 0;
    while (pos < kTaskSlots && list_[static_cast<std::size_t>(pos)].due <= due)
        ++pos;
    // WTLST4 pushes the last entry out; it must be an ENDTASK (and a task due after the last
    // entry overflows as well: WTABORT).
    if (pos == kTaskSlots || list_[kTaskSlots - 1].task != nullptr) {
        bailout(01203); // FILLED: NO ROOM IN THE INN
        return false;
    }
    const std::string_view name = task->name();
    const std::string_view phase = task->phaseName();
    for (int i = kTaskSlots - 1; i > pos; --i)
        list_[static_cast<std::size_t>(i)] = std::move(list_[static_cast<std::size_t>(i - 1)]);
    list_[static_cast<std::size_t>(pos)] = Slot{due, std::move(task), false};
    if (pos == 0)
        writeTime3();
    emit(EventKind::TaskQueue, name, phase, static_cast<std::uint32_t>(pos), dtForTrace);
    noteUsage();
    return true;
}

void Executive::writeTime3() {
    // TIME3 = 1.0 - (T1 - T): it overflows when the first task is due.
    const Mct head = list_[0].due;
    const Mct tick = machine_.time3Ticks();
    if (head > tick)
        machine_.writeTimer(Timer::Time3,
                            Word(static_cast<std::uint16_t>(kTimerOverflow - (head - tick))));
}

Mct Executive::dispatchTask() {
    // T3RUPT2: move the lists up, enter an ENDTASK at the bottom, set TIME3 for the new first
    // task (RUPTAGN if it is already due), then dispatch.
    Slot s = std::move(list_[0]);
    const Mct bottom = list_[kTaskSlots - 1].due + kEndTaskInterval;
    for (int i = 0; i < kTaskSlots - 1; ++i)
        list_[static_cast<std::size_t>(i)] = std::move(list_[static_cast<std::size_t>(i + 1)]);
    list_[kTaskSlots - 1] = Slot{bottom, nullptr, false};
    ruptagn_ = list_[0].due <= machine_.time3Ticks();
    if (!ruptagn_)
        writeTime3();
    ++stats_.tasksDispatched;
    if (!s.task) {
        t3Step_ = TaskStep::taskOver(endTaskHook_ ? endTaskHook_(*this) : cost::kEndTask);
        if (profiling_) account("task ENDTASK", t3Step_.cost);
        return t3Step_.cost;
    }
    if (s.killed) {
        t3Step_ = TaskStep::taskOver(2); // NULLTASK: TC TASKOVER
        if (profiling_) account(t3Account_, "T3RUPT", t3Step_.cost);
        return t3Step_.cost;
    }
    t3Task_ = std::move(s.task);
    emit(EventKind::TaskStart, t3Task_->name(), t3Task_->phaseName(), 0, 0);
    const Mct before = callCost_;
    t3Step_ = t3Task_->step(*this);
    if (profiling_) account(std::string("task ").append(t3Task_->name()), t3Step_.cost + (callCost_ - before));
    return t3Step_.cost + (callCost_ - before);
}

bool Executive::longcall(std::int64_t dtCs, TaskPtr task) {
    if (restartRequested_)
        return false;
    LMG_ASSERT(task != nullptr, "a long call needs a task");
    if (dtCs <= 0) {
        callCost_ += 20;
        poodoo(01204); // LONGP00H
        return false;
    }
    if (dtCs > 8192)
        return waitlist(8192, std::make_unique<LongCallTask>(dtCs - 8192, std::move(task), false));
    return waitlist(static_cast<std::int32_t>(dtCs),
                    std::make_unique<LongCallTask>(0, std::move(task), true));
}

bool Executive::killTask(WakeKey key) {
    for (Slot& s : list_) {
        if (s.task && !s.killed && s.task->key() == key) {
            s.killed = true;
            emit(EventKind::TaskKill, s.task->name(), s.task->phaseName(), 0,
                 static_cast<std::int32_t>(key));
            return true;
        }
    }
    return false;
}

int Executive::tasksPending() const {
    return static_cast<int>(
        std::count_if(list_.begin(), list_.end(), [](const Slot& s) { return s.task != nullptr; }));
}

std::vector<WaitlistEntry> Executive::waitlistContents() const {
    std::vector<WaitlistEntry> out;
    for (const Slot& s : list_)
        out.push_back(
            {s.due, s.task ? s.task->name() : std::string_view("ENDTASK"), s.task == nullptr});
    return out;
}

// ---- T4RUPT -------------------------------------------------------------------------------------

void Executive::setT4Monitor(int which, std::function<Mct(Executive&)> monitor) {
    LMG_ASSERT(which >= 0 && which < 4, which);
    monitors_[static_cast<std::size_t>(which)] = std::move(monitor);
}

Mct Executive::t4Rupt() {
    auto setTime4 = [this](Mct ticks) {
        machine_.writeTimer(Timer::Time4, Word(static_cast<std::uint16_t>(kTimerOverflow - ticks)));
    };
    Mct c = cost::kT4Entry;
    if (quickLeft_ == 0) {
        // NORMT4: DSRUPTSW counts 7, 6, ... 0 and selects the T4JUMP monitor.
        const int idx = dsruptCount_ >= 1 ? dsruptCount_ - 1 : 7;
        dsruptCount_ = idx;
        // CDRVE: DSPTAB+11 first, else DSPOUT (the DSKY driver writes channel 10).
        bool sent = false;
        if (dsky_) {
            c += dsky_->cdrve();
            sent = dsky_->relaysLatched();
        } else {
            machine_.writeChannel(chan::kOut0, 0); // NODSPOUT
        }
        c += cost::kT4Hang20;
        if (sent) {
            // HANG20: five 20 ms passes follow, alternately releasing and sending relays.
            quickLeft_ = 5;
            setTime4(2);
        } else {
            setTime4(12); // NODSPOUT: 120MRUPT
        }
        // PROCEEDE: the PRO key (channel 32 bit 14, 0 = pressed) every 120 ms.
        if (dsky_)
            c += dsky_->proceede(machine_.readChannel(chan::kChan32));
        // T4JUMP: RCSMONIT+RRAUTCHK, RRAUTCHK, IMUMON, DAPT4S, twice round the eight passes.
        c += cost::kT4Jump;
        switch (idx % 4) {
        case 0:
            c += monitors_[0](*this) + monitors_[1](*this);
            break;
        case 1:
            c += monitors_[1](*this);
            break;
        case 2:
            c += monitors_[2](*this);
            break;
        default:
            c += monitors_[3](*this);
            break;
        }
    } else {
        c += cost::kT4Quick;
        // QUIKDSP: QUIKOFF after a pass that latched a word, else the next due entry.
        const bool wasLatched = dsky_ && dsky_->relaysLatched();
        if (dsky_)
            c += dsky_->quikdsp();
        else
            machine_.writeChannel(chan::kOut0, 0);
        if (wasLatched || (dsky_ && dsky_->relaysLatched())) {
            --quickLeft_; // QUIKRUPT
            setTime4(2);
        } else {
            // NODSPY/SYNCT4: skip the remaining passes, keeping the 120 ms cycle (ADS TIME4).
            const Mct v = machine_.readTimer(Timer::Time4).bits;
            const Mct k = static_cast<Mct>(quickLeft_);
            machine_.writeTimer(Timer::Time4,
                                Word(static_cast<std::uint16_t>((v + kTimerOverflow * k - 2 * k) %
                                                                kTimerOverflow)));
            c += 4 * k;
            quickLeft_ = 0;
        }
    }
    return c + cost::kResume + callCost_;
}

// ---- interrupts ---------------------------------------------------------------------------------

void Executive::setInterruptHandler(Interrupt which, InterruptBody body) {
    LMG_ASSERT(which != Interrupt::T3 && which != Interrupt::T4,
               "T3RUPT and T4RUPT belong to the executive", agc::interruptName(which));
    handlers_[agc::index(which)] = std::move(body);
}

// ---- alarms -------------------------------------------------------------------------------------

void Executive::recordAlarm(std::uint16_t code) {
    ++stats_.alarms;
    callCost_ += cost::kAlarm;
    const Word w(code);
    if (failreg_[0].isPlusZero()) {
        failreg_[0] = w;
        if (dsky_)
            dsky_->progAlarm(); // PROGLARM: OCT 40400 into DSPTAB+11
    } else if (failreg_[1].isPlusZero()) {
        failreg_[1] = w;
    } else if ((failreg_[2].bits & 037777) == 0) {
        failreg_[2] = w;
    } else {
        failreg_[2] = Word(static_cast<std::uint16_t>(code | kBit15)); // MULTFAIL
    }
}

void Executive::alarm(std::uint16_t code) {
    if (restartRequested_)
        return;
    recordAlarm(code);
    emit(EventKind::Alarm, {}, {}, code, 0);
}

void Executive::bailout(std::uint16_t code) {
    if (restartRequested_)
        return;
    recordAlarm(code);
    emit(EventKind::Alarm, {}, {}, code, 1);
    restartRequested_ = true;
    restartKind_ = RestartKind::Software;
    if (!inStep_ && !inIsr_)
        machine_.preemptForeground(true);
}

void Executive::poodoo(std::uint16_t code) {
    if (restartRequested_)
        return;
    recordAlarm(code);
    emit(EventKind::Alarm, {}, {}, code, 2);
    if (poodooHandler_) {
        poodooHandler_(*this, code);
        return;
    }
    // GOP00DOO without SERVICER: V37KLEAN, MR.KLEAN, WHIMPER.
    clearGroups(077);
    softwareRestart();
}

void Executive::clearFailreg() { failreg_ = {}; }

void Executive::setFailreg(int i, Word w) {
    LMG_ASSERT(i >= 0 && i < 3, i);
    failreg_[static_cast<std::size_t>(i)] = w;
}

void Executive::softwareRestart() {
    if (restartRequested_)
        return;
    restartRequested_ = true;
    restartKind_ = RestartKind::Software;
    if (!inStep_ && !inIsr_)
        machine_.preemptForeground(true);
}

// ---- restart protection -------------------------------------------------------------------------

void Executive::defineRestart(int group, int phase, RestartPoint first, RestartPoint second) {
    LMG_ASSERT(group >= 1 && group <= kGroups, group);
    LMG_ASSERT(phase >= 2 && phase <= 0177, "table phases are 2..127", phase);
    LMG_ASSERT(phase % 2 == 0 || second.empty(), "an odd phase has one entry", group, phase);
    table_[{group, phase}] = {std::move(first), std::move(second)};
}

void Executive::phaseChange(int group, int phase, bool setTbase, bool setLongbase) {
    if (restartRequested_)
        return;
    LMG_ASSERT(group >= 1 && group <= kGroups, group);
    LMG_ASSERT(phase >= 0 && phase <= 0177, phase);
    callCost_ += cost::kPhaschng;
    Group& g = groups_[static_cast<std::size_t>(group - 1)];
    g.phase = phase;
    g.variable = false;
    g.point = RestartPoint{};
    if (setTbase)
        g.tbase = machine_.clockCs();
    if (setLongbase)
        g.longbase = machine_.clockCs();
    emit(EventKind::PhaseChange, {}, {}, static_cast<std::uint32_t>(group), phase);
}

void Executive::fastPhaseChange(int group, int phase, bool setTbase) {
    if (restartRequested_)
        return;
    const Mct before = callCost_;
    phaseChange(group, phase, setTbase);
    // GNUTFAZ5: CS TIME1, TS TBASE5; GNUFAZE5: TS L, CS L, DXCH -PHASE5, TC Q.
    callCost_ = before + (setTbase ? cost::kFastPhaseTbase : cost::kFastPhase);
}

void Executive::phaseChangeVariable(int group, RestartPoint point, bool setTbase) {
    if (restartRequested_)
        return;
    LMG_ASSERT(group >= 1 && group <= kGroups, group);
    LMG_ASSERT(!point.empty(), "a variable phase needs something to restart", group);
    callCost_ += cost::kPhaschng;
    Group& g = groups_[static_cast<std::size_t>(group - 1)];
    g.phase = 0;
    g.variable = true;
    g.point = std::move(point);
    if (setTbase)
        g.tbase = machine_.clockCs();
    emit(EventKind::PhaseChange, {}, {}, static_cast<std::uint32_t>(group), -1);
}

void Executive::phaseChangeCombined(int group, int fixedPhase, RestartPoint point, bool setTbase) {
    if (restartRequested_)
        return;
    LMG_ASSERT(point.kind == RestartPoint::Kind::Job, "type B restarts a job", group);
    phaseChangeVariable(group, std::move(point), setTbase);
    groups_[static_cast<std::size_t>(group - 1)].phase = fixedPhase;
}

int Executive::phase(int group) const {
    LMG_ASSERT(group >= 1 && group <= kGroups, group);
    const Group& g = groups_[static_cast<std::size_t>(group - 1)];
    return g.variable && g.phase == 0 ? -1 : g.phase;
}

void Executive::clearGroups(unsigned mask) {
    for (int g = 1; g <= kGroups; ++g) {
        if (mask & (1u << (g - 1))) {
            Group& gr = groups_[static_cast<std::size_t>(g - 1)];
            gr.phase = 0;
            gr.variable = false;
            gr.point = RestartPoint{};
        }
    }
}

void Executive::restartPoint(int g, const RestartPoint& p) {
    const Group& gr = groups_[static_cast<std::size_t>(g - 1)];
    switch (p.kind) {
    case RestartPoint::Kind::None:
        return;
    case RestartPoint::Kind::Job: {
        JobPtr j = p.makeJob();
        (void)(p.findvac ? findvac(p.priority, std::move(j)) : novac(p.priority, std::move(j)));
        return;
    }
    case RestartPoint::Kind::Task: {
        // FINDTIME: what is left of the delta time after TBASE, at least 1 cs.
        std::int64_t wait = 1;
        if (!p.immediate) {
            const std::int64_t dt = p.dtSource ? p.dtSource() : p.dt;
            const std::int64_t left = gr.tbase + dt - static_cast<std::int64_t>(machine_.clockCs());
            wait = std::max<std::int64_t>(1, left);
        }
        (void)waitlist(static_cast<std::int32_t>(std::min<std::int64_t>(wait, kMaxDelay)),
                       p.makeTask());
        return;
    }
    case RestartPoint::Kind::LongCall: {
        const std::int64_t dt = p.dtSource ? p.dtSource() : p.dt;
        const std::int64_t left = gr.longbase + dt - static_cast<std::int64_t>(machine_.clockCs());
        if (left <= 0)
            (void)waitlist(1, p.makeTask());
        else
            (void)longcall(left, p.makeTask());
        return;
    }
    }
}

void Executive::restartGroup(int g) {
    const Group gr = groups_[static_cast<std::size_t>(g - 1)];
    if (gr.variable)
        restartPoint(g, gr.point);
    if (gr.phase == 0)
        return;
    if (gr.phase == 1) {
        // G.1: restart the last display (INITDSP, FINDVAC at priority 14).
        if (displayRestart_)
            (void)findvac(prio::k14, displayRestart_());
        return;
    }
    const auto it = table_.find({g, gr.phase});
    LMG_ASSERT(it != table_.end(), "no restart table entry for the group's phase", g, gr.phase);
    restartPoint(g, it->second.first);
    // An even phase has a second entry, except under a type B change (its first entry only).
    if (gr.phase % 2 == 0 && !gr.variable)
        restartPoint(g, it->second.second);
}

Mct Executive::performRestart(RestartKind kind) {
    restartRequested_ = false;
    callCost_ = 0;
    inIsr_ = false;
    switch (kind) {
    case RestartKind::Fresh:
        break;
    case RestartKind::Software:
        ++stats_.softwareRestarts;
        break;
    case RestartKind::Hardware:
        ++stats_.hardwareRestarts;
        ++redoctr_; // GOPROG: INCR REDOCTR
        break;
    }
    unsigned mask = 0;
    if (kind != RestartKind::Fresh) {
        for (int g = 1; g <= kGroups; ++g) {
            const Group& gr = groups_[static_cast<std::size_t>(g - 1)];
            if (gr.phase != 0 || gr.variable)
                mask |= 1u << (g - 1);
        }
    }
    emit(EventKind::Restart, {}, {}, mask, static_cast<std::int32_t>(kind));

    // STARTSB1/STARTSB2: timers, core sets, VAC areas, the waitlist, and the channels.
    clearLists();
    machine_.andChannel(chan::kDsalmout, 030001); // keep ENGINE ON/OFF and ISS WARNING
    machine_.andChannel(chan::kChan12, 027470);   // keep IMU flags, gimbal trims, RR lock-on
    machine_.andChannel(chan::kChan13, 074160);   // keep telemetry, trap and T6 flags
    machine_.orChannel(chan::kChan13, agc::ch13::kResetTrap31A); // re-enable RUPT10
    machine_.andChannel(chan::kChan14, agc::ch14::kGyroEnable);
    switch (kind) {
    case RestartKind::Fresh:
        // SLAP1/DOFSTART: FAILREG and REDOCTR cleared, engine off, channels 12-14 cleared, every
        // group inactive (MR.KLEAN). The lamps (all but GIMBAL LOCK and NO ATT off) are the DSKY
        // driver's, below.
        failreg_ = {};
        redoctr_ = 0;
        machine_.writeChannel(chan::kDsalmout, agc::ch11::kEngineOff);
        machine_.writeCounter(agc::Counter::Thrust, Word::minusZero());
        machine_.writeChannel(chan::kChan12, 0);
        machine_.writeChannel(chan::kChan13, 0);
        machine_.writeChannel(chan::kChan14, 0);
        clearGroups(077);
        break;
    case RestartKind::Hardware:
        // GOPROG: the thrust drive comes back on (PROG, GIMBAL LOCK and NO ATT survive: the DSKY
        // driver's lamp rule).
        machine_.orChannel(chan::kChan14, agc::ch14::kThrustDrive);
        break;
    case RestartKind::Software:
        break;
    }
    // STARTSB2's DSPOFF and the interface displays; SLAP1's and GOPROG's lamp rules.
    if (dsky_)
        dsky_->restart(kind);
    if (restartHook_)
        restartHook_(*this, kind);

    // NXTRST: groups 6 down to 1.
    Mct groupsCost = 0;
    for (int g = kGroups; g >= 1; --g) {
        if (!(mask & (1u << (g - 1))))
            continue;
        groupsCost += cost::kRestartPerGroup;
        restartGroup(g);
    }
    return cost::kRestart + groupsCost + callCost_;
}

} // namespace lmg::exec
