// The state in guidance coordinates and the landing site: RGVGCALC with the LOOKANGL display
// and the single-precision arcsine it calls, REDESIG, TTFINCR, and the pieces of NEWPHASE
// (Luminary099 LUNAR_LANDING_GUIDANCE_EQUATIONS pages 801-807). One statement per instruction;
// the comments are the listing's.
#pragma once

#include <lmg/programs/erasable_nav.hpp>
#include <lmg/programs/guidance_common.hpp>
#include <lmg/programs/ttf8cl.hpp>

namespace lmg::programs {

/// RGVGCALC (pages 806-807), entered from PREGUIDE or after REDESIG, to BRSPOT3:
///     ANGTERM = V + R x WM, VGU = CG ANGTERM, VHORIZ = 8 |(0, VG2, VG1)|,
///     RGU = CG (R - LAND), RANGEDSP = |R - LAND|,
///     LOOKANGL = whole degrees of ARCSIN(UNIT(R - LAND) . XNBPIP) + 1/2 degree.
template <class A>
void rgvgcalc(Ctx<A>& c, GuidanceErasable<A>& g, const NavErasable<A>& nav, const BodyAxesErasable<A>& axes) {
    using namespace lmg::fixedpoint;
    const auto& k = llge<A>();
    using Vgu = typename A::template Dp<10, u::MPerCs>;
    intpret(c);                                               // RGVGCALC TC INTPRET (ENTER HERE TO RECOMPUTE RG AND VG)
    auto m1 = vload(c, nav.r_SM);                             //  VLOAD   VXV
    auto m2 = vxv(m1, g.WM);                                  //          R / WM
    auto m3 = vad(m2, nav.v_SM);                              //  VAD     VSR2 (RESCALE TO UNITS OF 2(9) M/CS)
    auto m4 = rescale<9>(m3);                                 //          V
    auto m5 = store(m4, g.ANGTERM);                           //  STORE   ANGTERM
    auto m6 = mxv(m5, g.CG);                                  //  MXV
    c.newWord();                                              //          CG (NO SHIFT SINCE ANGTERM IS DOUBLE SIZED)
    auto m7 = store(m6, g.VGU);                               //  STORE   VGU
    auto [m8, pVgu] = pddl(m7, inFixed(zeroConst<Vgu>()));    //  PDDL    VDEF (FORM (0,VG2,VG1) IN UNITS OF 2(10) M/CS)
    auto [m9, pVgx] = vdef(m8, pVgu);                         //          ZEROVECS
    (void)pVgx;
    auto m10 = abval(m9);                                     //  ABVAL   SL3
    auto m11 = rescale<7>(m10);
    auto m12 = stovl(m11, g.VHORIZ, nav.r_SM);                //  STOVL   VHORIZ (VHORIZ FOR DISPLAY DURING P65.) / R
    auto m13 = vsu(m12, g.LAND);                              //  VSU     PUSH (PUSH DOWN R - LAND)
    auto [m14, pRl] = push(m13);                              //          LAND
    auto m15 = mxv(m14, g.CG);                                //  MXV     VSL1
    auto m16 = rescale<24>(m15);                              //          CG
    auto m17 = store(m16, g.RGU);                             //  STORE   RGU
    auto m18 = abval(m17);                                    //  ABVAL
    c.newWord();
    auto m19 = stovl(m18, g.RANGEDSP, pRl);                   //  STOVL   RANGEDSP
    auto m20 = normunit(m19);                                 //  RTB     DOT (NOW IN MPAC IS SINE(LOOKANGL)/4)
    (void)dot(m20, axes.xnbpip_SM);                           //          NORMUNIT / XNBPIP
    exitInterpretive(c);                                      //  EXIT

    resetPushDown(c);                                         //  CA FIXLOC / TS PUSHLOC (RESET PUSH DOWN POINTER)
    auto a = ca(c, mpacHigh<2, u::One>(c));                   //  CA MPAC (COMPUTE LOOKANGLE ITSELF)
    const auto sin2 = doublTo(c, a);                          //  DOUBLE
    bankcallIn(c);                                            //  TC BANKCALL / CADR SPARCSIN -1
    auto angle = sparcsin(c, sin2);
    bankcallOut(c);
    angle = ad(c, angle, k.HALFDEG);                          //  AD 1/2DEG
    extend(c);                                                //  EXTEND
    // MP 180DEGS: the high word is the whole number of degrees.
    auto deg = relabel<14, u::One>(wholePart(mp(c, angle, k.DEG180)));
    (void)ts(c, deg, g.LOOKANGL);                             //  TS LOOKANGL (LOOKANGL FOR DISPLAY DURING P64)
}

/// What REDESIG did.
enum class RedesigOutcome : std::uint8_t {
    Moved,       //!< the line of sight was perturbed and LAND replaced (clicks consumed)
    FlagClear,   //!< REDFLAG clear: SKIP REDESIGNATION LOGIC
    TredesZero,  //!< TREDES has reached zero: SKIP REDESIGNATION LOGIC
};

/// REDESIG (pages 804-805), the LANDING SITE PERTURBATION EQUATIONS, entered from PREGUIDE in
/// APPRQUAD, on to RGVGCALC. With u = UNIT(LAND - R) and the half-unit YNBPIP:
///     u' = u + AZINCR YNB - ELINCR (YNB x u)   (half size)
///     if u'_x/2 >= DEPRCRIT then u'_x/2 = DEPRCRIT   (not too close to the horizon)
///     LAND = /LAND/ UNIT(R + (LAND_x - R_x)/u'_x u').
/// ELINCR1/AZINCR1 are taken into ELINCR/AZINCR (low words zeroed) and cleared, inhibited
/// against RUPT10 as in the listing (INTPRET's RELINT ends it). The routine has two FASTCHNG
/// restart points; redesigTake is REDESIG up to the first (Moved: the increments were taken).
template <class A, class Flags>
RedesigOutcome redesigTake(Ctx<A>& c, GuidanceErasable<A>& g, const Flags& flags) {
    using namespace lmg::fixedpoint;
    auto f = caBits(c, flagwrd6(flags));                       // REDESIG CA FLAGWRD6 (IS REDFLAG SET?)
    f = mask(c, f, flags::REDFLBIT);                          //         MASK REDFLBIT
    extend(c);                                                //         EXTEND
    if (bzf(c, f)) return RedesigOutcome::FlagClear;          //         BZF RGVGCALC (NO: SKIP REDESIGNATION LOGIC)
    const auto tr = ca(c, g.TREDES);                          //         CA TREDES (YES: HAS TREDES REACHED ZERO?)
    extend(c);                                                //         EXTEND
    // The paper's variant (GuidanceErasable::paperCutoff): PITFALL took its counts only while
    // TREDES was above zero, and "on the coming pass, the command counts are used" (Klumpp 1968,
    // Manual Steering), so the pass on which TREDES reaches zero still uses the counts taken
    // before it.
    const bool pending = g.paperCutoff && (g.ELINCR1.toPhysical() != 0 || g.AZINCR1.toPhysical() != 0);
    if (bzf(c, tr) && !pending) return RedesigOutcome::TredesZero; //  BZF RGVGCALC (YES: SKIP REDESIGNATION LOGIC)

    inhint(c);                                                //         INHINT
    auto el = ca(c, g.ELINCR1);                               //         CA ELINCR1
    (void)tsHigh(c, el, g.ELINCR);                            //         TS ELINCR
    auto az = ca(c, g.AZINCR1);                               //         CA AZINCR1
    (void)tsHigh(c, az, g.AZINCR);                            //         TS AZINCR
    return RedesigOutcome::Moved;
}

/// REDESIG after its first FASTCHNG: the increments cleared, LANDTEMP on the perturbed line of
/// sight (to the EXIT before the second FASTCHNG).
template <class A>
void redesigPerturb(Ctx<A>& c, GuidanceErasable<A>& g, const NavErasable<A>& nav,
                    const BodyAxesErasable<A>& axes) {
    using namespace lmg::fixedpoint;
    const auto& k = llge<A>();
    using Half = typename A::template Dp<1, u::One>;
    auto zero = ca(c, typename A::template Sp<0, u::One>{});  //         CA ZERO
    (void)ts(c, zero, g.ELINCR1);                             //         TS ELINCR1
    (void)ts(c, zero, g.AZINCR1);                             //         TS AZINCR1
    (void)tsLow(c, zero, g.ELINCR);                           //         TS ELINCR +1
    (void)tsLow(c, zero, g.AZINCR);                           //         TS AZINCR +1

    resetPushDown(c);                                         //         CA FIXLOC / TS PUSHLOC (SET PD TO 0)
    intpret(c);                                               //         TC INTPRET
    auto m1 = vload(c, g.LAND);                               //  VLOAD  VSU
    auto m2 = vsu(m1, nav.r_SM);                              //         LAND / R
    auto m3 = normunit(m2);                                   //  RTB    PUSH (PUSH DOWN UNIT (LAND - R))
    auto [m4, pU] = push(m3);                                 //         NORMUNIT
    auto m5 = vxv(m4, axes.ynbpip_SM);                        //  VXV    VSL1
    auto m6 = rescale<1>(m5);                                 //         YNBPIP
    auto m7 = vxsc(m6, g.ELINCR);                             //  VXSC   PDDL (PUSH DOWN - ELINCR(YNB * UNIT(LAND - R)))
    auto [m8, pEl] = pddl(m7, g.AZINCR);                      //         ELINCR / AZINCR
    auto m9 = vxsc(m8, axes.ynbpip_SM);                       //  VXSC   VSU
    auto m10 = vsu(m9, pEl);                                  //         YNBPIP
    auto m11 = vad(m10, pU);                                  //  VAD    PUSH (RESULTING VECTOR IS 1/2 REAL SIZE)
    auto [m12, pU2] = push(m11);

    auto m13 = dload(c, work<Half>(c, 0));                    //  DLOAD  DSU (MAKE SURE REDESIGNATION IS NOT
    auto m14 = dsu(m13, inFixed(k.DEPRCRIT));                 //         0 / DEPRCRIT   TOO CLOSE TO THE HORIZON.)
    if (!bmn(m14)) {                                          //  BMN    DLOAD
        auto m15 = dload(c, inFixed(k.DEPRCRIT));             //         REDES1 / DEPRCRIT
        auto w0 = work<Half>(c, 0);
        (void)store(m15, w0);                                 //  STORE  0
    }
    auto m16 = dload(c, component(g.LAND, 0));                // REDES1 DLOAD DSU
    auto m17 = dsu(m16, component(nav.r_SM, 0));              //         LAND / R
    auto m18 = ddv(m17, work<Half>(c, 0));                    //  DDV    VXSC
    auto m19 = vxsc(m18, pU2);                                //         0
    auto m20 = vad(m19, nav.r_SM);                            //  VAD    UNIT
    auto m21 = unitVector(m20);                               //         R
    auto m22 = vxsc(m21, g.absLAND);                          //  VXSC   VSL1
    auto m23 = rescale<24>(m22);                              //         /LAND/
    (void)store(m23, g.LANDTEMP);                             //  STORE  LANDTEMP
    exitInterpretive(c);                                      //  EXIT (LOOKANGL WILL BE COMPUTED AT RGVGCALC)
}

/// REDESIG after its second FASTCHNG: LAND = LANDTEMP, TCF RGVGCALC.
template <class A>
void redesigStore(Ctx<A>& c, GuidanceErasable<A>& g) {
    using namespace lmg::fixedpoint;
    for (int i = 0; i < 3; ++i) {                             //  EXTEND / DCA LANDTEMP / DXCH LAND (x3)
        extend(c);
        auto part = g.LAND[i];
        (void)dxch(c, dca(c, g.LANDTEMP[i]), part);
        g.LAND.set(i, part);
    }
    tcf(c);                                                   //  TCF RGVGCALC
}

/// REDESIG whole: redesigTake, FASTCHNG, redesigPerturb, FASTCHNG, redesigStore.
template <class A, class Flags>
RedesigOutcome redesig(Ctx<A>& c, GuidanceErasable<A>& g, const Flags& flags, const NavErasable<A>& nav,
                       const BodyAxesErasable<A>& axes) {
    const RedesigOutcome o = redesigTake<A>(c, g, flags);
    if (o != RedesigOutcome::Moved) return o;
    tc(c);                                                    //         TC FASTCHNG
    fastchng(c);
    redesigPerturb<A>(c, g, nav, axes);
    tc(c);                                                    //  TC FASTCHNG
    fastchng(c);
    redesigStore<A>(c, g);
    return RedesigOutcome::Moved;
}

/// Which Luminary's LLGE a routine follows where they differ (a mission's feature switch).
enum class LlgeVariant : std::uint8_t {
    Luminary099, //!< Apollo 11
    Luminary116, //!< Apollo 12: Noun 69 landing-site corrections (DLAND) in TTFINCR
};

/// The Executive's services TTFINCR asks for (the Luminary 116 Noun 69 path raises the job's
/// priority around its update of LAND).
struct TtfincrResult {
    bool priorityRaised = false; //!< PRIOCHNG to PRIO31 and back to PRIO20 (Luminary 116)
};

/// TTFINCR (pages 802-804), INCREMENT TTF/8, UPDATE LAND FOR LUNAR ROTATION:
///     TTF/8 = TTF/8 + (TPIP - TPIPOLD)/8,
///     LAND = /LAND/ UNIT(LAND - LAND (TPIP - TPIPOLD) x WM),
/// then TDISPSET, to BRSPOT2 (PREGUIDE). In Luminary 116 LAND = LANDTEMP + DLAND (the Noun 69
/// correction), /LAND/ = |LAND| and DLAND is zeroed, at raised priority (its LLGE page 804).
/// ttfincrRotate is TTFINCR up to its first FASTCHNG: LANDTEMP rotated, TTF/8TMP incremented.
template <class A>
void ttfincrRotate(Ctx<A>& c, GuidanceErasable<A>& g) {
    using namespace lmg::fixedpoint;
    intpret(c);                                               // TTFINCR TC INTPRET
    auto m1 = dload(c, g.TPIP);                               //  DLOAD  DSU
    auto m2 = dsu(m1, g.TPIPOLD);                             //         TPIP / TPIPOLD
    auto m3 = slr(m2, 11);                                    //  SLR    PUSH (SHIFT SCALES DELTA TIME TO 2(17) CSECS)
    auto m4 = asScale<17, u::Cs>(m3);
    auto [m5, pDt] = push(m4);                                //         11D
    auto m6 = vxsc(m5, g.LAND);                               //  VXSC   VXV
    auto m7 = vxv(m6, g.WM);                                  //         LAND / WM
    auto m8 = bvsu(m7, g.LAND);                               //  BVSU   RTB
    auto m9 = normunit(m8);                                   //         LAND / NORMUNIT
    auto m10 = vxsc(m9, g.absLAND);                           //  VXSC   VSL1
    auto m11 = rescale<24>(m10);                              //         /LAND/
    auto m12 = stodl(m11, g.LANDTEMP, pDt);                   //  STODL  LANDTEMP
    exitInterpretive(c);                                      //  EXIT
    (void)m12;

    // DXCH MPAC / DAS TTF/8TMP: the time since the last pass at 2^17 cs is that time / 8 at
    // 2^14 cs, the scale of TTF/8.
    const auto dt = dxchMpac<14, u::Cs>(c, AccDp<A, 14, u::Cs>{});
    das(c, dt, g.TTF8TMP);                                    //  DAS    TTF/8TMP (NOW HAVE INCREMENTED TTF/8 IN TTF/8TMP)
}

/// TTFINCR after its FASTCHNG: TTF/8 = TTF/8TMP, LAND = LANDTEMP (L116: + DLAND at raised
/// priority, DLAND zeroed after the FASTCHNG that follows), TDISPSET. Up to the L099 TC FASTCHNG
/// "SINCE REDESIG MAY CHANGE LANDTEMP" (which, with BRSPOT2, is the caller's: ttfincr()).
template <class A>
TtfincrResult ttfincrStore(Ctx<A>& c, GuidanceErasable<A>& g, LlgeVariant variant = LlgeVariant::Luminary099) {
    using namespace lmg::fixedpoint;
    TtfincrResult out;
    extend(c);                                                //  EXTEND
    (void)dxch(c, dca(c, g.TTF8TMP), g.TTF8);                 //  DCA TTF/8TMP / DXCH TTF/8
    if (variant == LlgeVariant::Luminary099) {
        for (int i = 0; i < 3; ++i) {                         //  EXTEND / DCA LANDTEMP / DXCH LAND (x3)
            extend(c);
            auto part = g.LAND[i];
            (void)dxch(c, dca(c, g.LANDTEMP[i]), part);
            g.LAND.set(i, part);
        }
        tc(c);                                                //  TC TDISPSET
        tdispset(c, g);
    } else {
        tc(c);                                                //  TC TDISPSET
        tdispset(c, g);
        other(c);                                             //  CAF PRIO31 (TEMPORARILY OVER-PRIO CHARIN)
        tc(c);                                                //  TC PRIOCHNG
        out.priorityRaised = true;
        intpret(c);                                           //  TC INTPRET
        auto n1 = vload(c, g.LANDTEMP);                       //  VLOAD  VAD (ADD IN CORRECTION FROM NOUN 69)
        auto n2 = vad(n1, g.DLAND);                           //         LANDTEMP / DLAND
        auto n3 = store(n2, g.LAND);                          //  STORE  LAND
        auto n4 = abval(n3);                                  //  ABVAL (RECOMPUTE /LAND/)
        c.newWord();
        (void)store(n4, g.absLAND);                           //  STORE  /LAND/
        exitInterpretive(c);                                  //  EXIT
        tc(c);                                                //  TC FASTCHNG (SINCE REDESIG MAY CHANGE LANDTEMP)
        fastchng(c);
        other(c);                                             //  CAF EBANK5
        other(c);                                             //  TS EBANK
        other(c);                                             //  CAF ZERO (ZERO N 69 REGISTERS)
        c.charge(6 * mct::kTs);                               //  TS DLAND ... TS DLAND +5
        g.DLAND = typename A::template Vec<24, u::M>{};
        other(c);                                             //  CAF EBANK7
        other(c);                                             //  TS EBANK
        other(c);                                             //  CAF PRIO20
        tc(c);                                                //  TC PRIOCHNG
    }
    return out;
}

/// BRSPOT2 (page 804): INDEX WCHPHASE / TCF PREGUIDE, the pre-guidance dispatch.
template <class A>
void brspot2(Ctx<A>& c) {
    using namespace lmg::fixedpoint;
    index(c);                                                 // BRSPOT2 INDEX WCHPHASE
    tcf(c);                                                   //  TCF PREGUIDE
    tcf(c);                                                   //  (PREGUIDE table)
}

/// TTFINCR whole (TTFINCR .. BRSPOT2): ttfincrRotate, FASTCHNG, ttfincrStore, (L099) FASTCHNG,
/// BRSPOT2.
template <class A>
TtfincrResult ttfincr(Ctx<A>& c, GuidanceErasable<A>& g, LlgeVariant variant = LlgeVariant::Luminary099) {
    ttfincrRotate<A>(c, g);
    tc(c);                                                    //  TC FASTCHNG
    fastchng(c);
    const TtfincrResult out = ttfincrStore<A>(c, g, variant);
    if (variant == LlgeVariant::Luminary099) {
        tc(c);                                                //  TC FASTCHNG (SINCE REDESIG MAY CHANGE LANDTEMP)
        fastchng(c);
    }
    brspot2<A>(c);
    return out;
}

/// Where GUILDRET's dispatch goes (BRSPOT1 INDEX WCHPHASE / TCF NEWPHASE, page 802).
enum class NewphaseTarget : std::uint8_t {
    Ttfincr,  //!< not the first pass of a phase, or IGNALG/BRAKQUAD (NEWPHASE: TCF TTFINCR)
    Startp64, //!< first pass of APPRQUAD
    P65start, //!< first pass of VERTICAL
};

/// GUILDRET +2 (page 802), the initialization of each pass (IGNALG enters here too): TPIPOLD =
/// TPIP, then (after a FASTCHNG restart point) guildretDispatch. This part: EXTEND / DCA TPIP /
/// DXCH TPIPOLD.
template <class A>
void guildretSaveTpip(Ctx<A>& c, GuidanceErasable<A>& g) {
    using namespace lmg::fixedpoint;
    extend(c);                                                // +2  EXTEND
    (void)dxch(c, dca(c, g.TPIP), g.TPIPOLD);                 //     DCA TPIP / DXCH TPIPOLD
}

/// GUILDRET after its FASTCHNG: TPIP = PIPTIME1, TTF/8TMP = TTF/8, and CCS FLPASS0: later passes
/// go straight to TTFINCR, a phase's first pass through NEWPHASE.
template <class A>
NewphaseTarget guildretDispatch(Ctx<A>& c, GuidanceErasable<A>& g, const NavErasable<A>& nav) {
    using namespace lmg::fixedpoint;
    extend(c);                                                //     EXTEND
    (void)dxch(c, dca(c, nav.pipTime1), g.TPIP);              //     DCA PIPTIME1 / DXCH TPIP
    extend(c);                                                //     EXTEND
    (void)dxch(c, dca(c, g.TTF8), g.TTF8TMP);                 //     DCA TTF/8 / DXCH TTF/8TMP
    if (ccs(c, g.FLPASS0).branch == 0) {                      //     CCS FLPASS0
        tcf(c);                                               //     TCF TTFINCR
        return NewphaseTarget::Ttfincr;
    }
    const int phase = intOf(g.WCHPHASE);
    index(c);                                                 // BRSPOT1 INDEX WCHPHASE
    tcf(c);                                                   //     TCF NEWPHASE
    if (phase <= 0) { tcf(c); return NewphaseTarget::Ttfincr; } // NEWPHASE: TCF TTFINCR (IGNALG, BRAKQUAD)
    tcf(c);
    return phase == 1 ? NewphaseTarget::Startp64 : NewphaseTarget::P65start;
}

/// GUILDRET +2 whole: guildretSaveTpip, TC FASTCHNG, guildretDispatch.
template <class A>
NewphaseTarget guildret(Ctx<A>& c, GuidanceErasable<A>& g, const NavErasable<A>& nav) {
    guildretSaveTpip<A>(c, g);
    tc(c);                                                    //     TC FASTCHNG
    fastchng(c);
    return guildretDispatch<A>(c, g, nav);
}

/// What STARTP64 and P65START ask of the rest of the system.
struct PhaseStartEffects {
    int newMode = 0;            //!< NEWMODEX: the major mode to display (64, 65)
    Word chan13Wor;             //!< bits ORed into channel 13 (BIT12: enable RUPT10)
    bool permitXAxisOverride = false; //!< DOWNFLAG XOVINFLG (PERMIT X-AXIS OVERRIDE)
};

/// STARTP64 (page 802), the first pass of APPRQUAD: TTF/8 is augmented by DELTTFAP, RUPT10 is
/// enabled (REDESMON's hand-controller monitor) and REDFLAG cleared; on to TTFINCR.
template <class A, class Flags>
PhaseStartEffects startp64(Ctx<A>& c, GuidanceErasable<A>& g, Flags& flags) {
    using namespace lmg::fixedpoint;
    PhaseStartEffects e;
    tc(c);                                                    // STARTP64 TC NEWMODEX / DEC 64
    e.newMode = 64;
    const auto d = ca(c, g.pad.DELTTFAP);                     //          CA DELTTFAP (AUGMENT TTF/8)
    (void)adsHigh(c, d, g.TTF8TMP);                           //          ADS TTF/8TMP
    other(c);                                                 //          CA BIT12 (ENABLE RUPT10)
    extend(c);                                                //          EXTEND
    other(c);                                                 //          WOR CHAN13
    e.chan13Wor = llge<A>().BIT12;
    downflag(c, flagwrd6(flags), flags::REDFLBIT);            //          TC DOWNFLAG / ADRES REDFLAG (INITIALIZE REDESIGNATION FLAG)
    return e;                                                 //  (CONTINUE TO TTFINCR)
}

/// P65START (page 802), the first pass of VERTICAL: WCHVERT = -2 (P65), X-axis override
/// permitted; on to TTFINCR.
template <class A>
PhaseStartEffects p65start(Ctx<A>& c, GuidanceErasable<A>& g) {
    using namespace lmg::fixedpoint;
    PhaseStartEffects e;
    tc(c);                                                    // P65START TC NEWMODEX / DEC 65
    e.newMode = 65;
    auto w = cs(c, llge<A>().TWO);                            //          CS TWO
    (void)ts(c, w, g.WCHVERT);                                //          TS WCHVERT
    c.charge(1 + 19);                                         //          TC DOWNFLAG / ADRES XOVINFLG
    e.permitXAxisOverride = true;
    tcf(c);                                                   //          TCF TTFINCR
    return e;
}

} // namespace lmg::programs
