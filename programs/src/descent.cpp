// DescentPrograms (descent.hpp): the installation, P63DISPS -2, and the subroutines the descent
// programs' jobs and tasks share (STCLOK2, NULLCLOK, GOTOPOOH).
#include "descent_internal.hpp"

#include <lmg/programs/pinball/pinball.hpp>

namespace lmg::programs {

using fixedpoint::AgcArith;
using fixedpoint::FloatArith;

template <class A>
DescentPrograms<A>::DescentPrograms(Lgc& lgc, DescentRefs<A> refs, LlgeVariant variant, DescentHooks hooks,
                                    RedesignationMode mode)
    : lgc_(lgc), x_(lgc.executive()), r_(refs), variant_(variant), hooks_(std::move(hooks)), mode_(mode) {
    // The paper's variant shows its own steering cutoff in TREDES (TDISPSET, docs/programs.md).
    r_.g.paperCutoff = mode == RedesignationMode::Paper;
}

template <class A>
DescentPrograms<A>::~DescentPrograms() = default;

template <class A>
void DescentPrograms<A>::install() {
    lgc_.registerProgram(63, [this] { return descent::makeP63lm(*this); });
    lgc_.registerProgram(68, [this] { return descent::makeLandjunk(*this); });
    x_.setInterruptHandler(agc::Interrupt::Rupt10, [this](exec::Executive& x) { return descent::pitfall(*this, x); });
    x_.setInterruptHandler(agc::Interrupt::Key2, [this](exec::Executive& x) { return descent::markrupt(*this, x); });
}

template <class A>
exec::Step DescentPrograms<A>::p63disps(exec::Executive& x) {
    // -2 TC PHASCHNG / OCT 00035 (KILL GROUP 5 ... RETAIN ONLY THE PIPA TASK); P63DISPS CAF V06N63;
    // DISPCOMN TC BANKCALL / CADR REGODSPR; ENDLLJOB TCF ENDOFJOB.
    x.phaseChange(5, 3);
    (void)lgc_.displayJob(x, pinball::displays::regodsp(6, 63));
    return exec::Step::end(2 + descent::kBankcall + 80 + 1);
}

template <class A>
agc::Mct DescentPrograms<A>::stclok2(exec::Executive& x, Word dispdex) {
    // STCLOK2 TS DISPDEX; STCLOK3: TBASE4; (TIG - TIME2) with the high word masked to LOW5, DV
    // 1SEC: CLOKTASK in the remainder + 2 cs, so that CLOKJOB's TTOGO ticks just after each whole
    // second before TIG; 2PHSCHNG 6.3 (CLOKTASK's restart protection: not modelled).
    r_.burn.DISPDEX = dispdex;
    long long dt = std::llround(r_.burn.TIG.toPhysical()) - static_cast<long long>(x.machine().clockCs());
    long long rem = 0;
    if (dt > 0) {
        const long long hi = (dt >> 14) & 037, lo = dt & 037777;
        rem = (hi * 16384 + lo) % 100;
    }
    (void)x.waitlist(static_cast<std::int32_t>(rem + 2), descent::makeClokTask(*this));
    return 2 + 2 + 2 + 3 + 3 + 3 + 3 + 2 + 2 + 2 + 6 + 2 + 2 + 2 + descent::k2phschng + 4;
}

template <class A>
agc::Mct DescentPrograms<A>::nullclok(exec::Executive& x) {
    // NULLCLOK: NOULLAGE, KILLTASK ULLGTASK (DON'T LET IT COME ON, EITHER ...), PHASCHNG group 1
    // off (NOT EVEN IF THERE'S A RESTART), CA Z / TS DISPDEX (KILL CLOKTASK).
    r_.flags.clear(flags::ULLAGFLG);
    (void)x.killTask(kUllgtaskKey);
    x.clearGroups(1u << 0);
    r_.burn.DISPDEX = Word(05);
    return 1 + 2 + 6 + 40 + descent::kPhaschng + 4 + 2;
}

template <class A>
agc::Mct DescentPrograms<A>::gotoPooh(exec::Executive& x) {
    return lgc_.gotoPooh(x);
}

template <class A>
void DescentPrograms<A>::setAvgExit(AvgExitPoint e) {
    log_.avgExit = e;
    log_.avgExitSet = true;
    if (hooks_.setAvgExit)
        hooks_.setAvgExit(e);
}

template <class A>
typename A::template Dp<28, u::Cs> DescentPrograms<A>::timeNow(const exec::Executive& x) const {
    return descent::timeWord<A>(x.machine());
}

template class DescentPrograms<AgcArith>;
template class DescentPrograms<FloatArith>;

} // namespace lmg::programs
