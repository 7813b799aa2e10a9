// LandingSoftware (landing_software.hpp): FlightSoftware and DescentPrograms on one erasable.
#include <lmg/programs/landing_software.hpp>

#include "twin_registry.hpp"

#include <cmath>
#include <type_traits>

namespace lmg::programs {

using fixedpoint::AgcArith;
using fixedpoint::FloatArith;

namespace {

namespace fp = lmg::fixedpoint;

/// PREREAD's own basic code and the NORMLIZE interpretive pass (two MXVs, MUNGRAV, the stores) as
/// one estimate [E]: NORMLIZE is a job in the listing (FINDVAC at PRIO20); here it runs inside
/// the TIG-30 task, before READACCS is first due, which leaves SERVICER's first pass the same.
constexpr Mct kPrereadCost = 40 + 320;

constexpr double kMuMoon = 4.902778e12; //!< m^3/s^2 (MUNGRAV's -MU/|R|^2)

} // namespace

template <class A>
LandingSoftware<A>::LandingSoftware(Lgc& lgc, LlgeVariant variant, RedesignationMode mode) : lgc_(lgc) {
    exec::Executive& x = lgc.executive();
    flight_ = std::make_unique<FlightSoftware<A>>(x, &lgc);
    FlightErasable<A>& e = flight_->erasable();
    e.variant = variant;

    ErasableRegistry& reg = lgc.erasable();
    if constexpr (A::kFixed) {
        reg.addStruct(burn_);
        // Noun 69's components (Luminary116 ERASABLE_ASSIGNMENTS: DLANDX, Y, Z are DLAND, +2, +4).
        reg.add("DLANDX", e.guid.DLAND.w.data() + 0, 2);
        reg.add("DLANDY", e.guid.DLAND.w.data() + 2, 2);
        reg.add("DLANDZ", e.guid.DLAND.w.data() + 4, 2);
    } else {
        registerTwin(reg, burn_);
        // V25 N69 stores the two words of each component: the value is set from them (the high
        // word's store is followed by the low word's, as Pinball's DP load makes them).
        static constexpr const char* kNames[3] = {"DLANDX", "DLANDY", "DLANDZ"};
        for (int i = 0; i < 3; ++i) {
            auto staged = std::make_shared<std::array<Word, 2>>();
            auto& comp = e.guid.DLAND.f[static_cast<std::size_t>(i)];
            reg.addComputed(
                kNames[i], 2,
                [&comp](int k) {
                    const auto w = fp::Dp<0, fp::unit::One>::fromPhysical(comp).value;
                    return w.w[static_cast<std::size_t>(k)];
                },
                [&comp, staged](int k, Word w) {
                    (*staged)[static_cast<std::size_t>(k)] = w;
                    comp = fp::DpWords{(*staged)[0], (*staged)[1]}.fraction();
                });
        }
    }

    DescentHooks hooks;
    hooks.preread = [this](exec::Executive&) {
        // PREREAD: NORMLIZE, then PIPASR +3 (the PIPAs cleared, PIPTIME now), GNUFAZE5 and
        // READACCS in 2 s ("PREREAD ENDS THIS TASK").
        normlize();
        const auto pipTime1 = erasable().nav.pipTime1;
        flight_->startAverageG();
        erasable().nav.pipTime = pipTime1; // NORMLIZE's PIPTIME: the state's time
        return exec::TaskStep::taskOver(kPrereadCost);
    };
    hooks.setAvgExit = [this](AvgExitPoint p) {
        erasable().avgexit = p == AvgExitPoint::Lunland     ? AvgExit::Lunland
                             : p == AvgExitPoint::P63Disps ? AvgExit::P63Disps
                                                           : AvgExit::Servexit;
    };
    descent_ = std::make_unique<DescentPrograms<A>>(
        lgc, DescentRefs<A>{e.nav, e.guid, e.axes, e.att, e.thr, e.p66, burn_, e.flags}, variant, std::move(hooks),
        mode);
    descent_->install();
}

template <class A>
LandingSoftware<A>::~LandingSoftware() = default;

template <class A>
void LandingSoftware<A>::normlize() {
    // NORMLIZE (Luminary099 SERVICER): VLOAD RN1 / VSL6 MXV REFSMMAT / STCALL R MUNGRAV, VLOAD VN1
    // VSL1 MXV REFSMMAT / STORE V, PIPTIME = PIPTIME1. The rotation and MUNGRAV are computed from
    // the words' values and stored at R's and V's scales (as the coasting integration is).
    auto& nav = erasable().nav;
    const auto m = nav.refsmmat.toPhysical();
    const auto rn = nav.rn1.toPhysical();
    const auto vn = nav.vn1.toPhysical();
    std::array<double, 3> r{}, v{};
    for (std::size_t i = 0; i < 3; ++i) {
        r[i] = m[i][0] * rn[0] + m[i][1] * rn[1] + m[i][2] * rn[2];
        v[i] = m[i][0] * vn[0] + m[i][1] * vn[1] + m[i][2] * vn[2];
    }
    nav.r_SM = decltype(nav.r_SM)::fromPhysical(r).value;
    nav.v_SM = decltype(nav.v_SM)::fromPhysical(v).value;
    const double rr = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    const double gs = -kMuMoon / (rr * rr) / 100.0 / rr; // GDT/2: gravity x 1 s at m/cs, times unit(R)
    nav.gdt2_SM = decltype(nav.gdt2_SM)::fromPhysical({r[0] * gs, r[1] * gs, r[2] * gs}).value;
    nav.pipTime = nav.pipTime1;
}

template class LandingSoftware<AgcArith>;
template class LandingSoftware<FloatArith>;

} // namespace lmg::programs
