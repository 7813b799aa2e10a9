// The time-to-go cubic: TTF/8CL, Klumpp's root finder ROOTPSRS, and TDISPSET (Luminary099
// LUNAR_LANDING_GUIDANCE_EQUATIONS pages 807-808 and 822-826). One statement per instruction;
// the comments are the listing's.
#pragma once

#include <lmg/programs/guidance_common.hpp>

#include <array>

namespace lmg::programs {

/// How TTF/8CL ended: converged (on to QUADGUID), or the TTF-failure branch of WHATALM.
enum class Ttf8clOutcome : std::uint8_t {
    Converged,     //!< TTF/8 corrected, TDISPSET done: QUADGUID follows
    Alarm1406,     //!< 1406ALM (BRAKQUAD, APPRQUAD): TTF/8 is left unchanged
    Alarm1406P00,  //!< 1406P00 (IGNALG): P00DOO 1406
};

namespace detail {

/// One pass of DERCLOOP (page 824) with A(I) in MPAC and I - 1 in A: DERCOF(I-1) = I x A(I) to
/// the derivative table, A(I-1) to MPAC. Returns A after CCS PWRCNT (DABS, the next I - 1) and
/// whether the loop goes on.
template <class A, int K, class U, class Lower, class Der>
bool dercloop(Ctx<A>& c, fx::Acc<A, 14, u::One>& a, const Lower& lower, Der& dercof) {
    using namespace lmg::fixedpoint;
    const auto& k = llge<A>();
    Count<A> pwrcnt;
    (void)ts(c, a, pwrcnt);                         // DERCLOOP TS PWRCNT (LOOP COUNTER)
    a = ad(c, a, k.ONE);                            //          AD ONE
    (void)dmpnsub<K, U>(c, a);                      //          TC DMPNSUB (DERCOF = I X A(I) IN MPAC)
    extend(c);                                      //          EXTEND
    index(c);                                       //          INDEX PWRPTR
    const auto next = dca(c, lower);                //          DCA 1
    const auto der = dxchMpac<K, U>(c, next);       //          DXCH MPAC ((I-1) TO MPAC, FETCHING DERCOF)
    index(c);                                       //          INDEX DERPTR
    (void)dxch(c, der, dercof);                     //          DXCH 3 (DERCOF TO DER TABLE)
    other(c);                                       //          CS TWO
    other(c);                                       //          ADS PWRPTR (DECREMENT PWR POINTER)
    other(c);                                       //          CS TWO
    other(c);                                       //          ADS DERPTR (DECREMENT DER POINTER)
    const auto r = ccs(c, pwrcnt);                  //          CCS PWRCNT
    a = r.dabs;
    if (r.branch != 0) return false;                //          (+0: falls out to ROOTLOOP)
    tcf(c);                                         //          TCF DERCLOOP
    return true;
}

} // namespace detail

/// ROOTPSRS (page 823), entered by TC ROOTPSRS with the guess in MPAC, A = TABLTTFL (the
/// address TABLTTF +3) and L = N - 1 = 2: one root of A(3) x^3 + ... + A(0) by Newton's method,
/// at most eight corrections. Returns true on convergence (the normal return to LOC+3) with
/// the root in MPAC and the iteration count in MPAC+2; false after the ninth correction (the
/// return to LOC+1, "OUTPUTS ARE NOT TO BE TRUSTED": MPAC+2 holds what the last ABS left).
/// MODE counts the iterations, as the listing uses it. ROOTPS, DXCRIT and the derivative
/// table are g's fields (see erasable_guidance.hpp for where the flight code keeps them).
template <class A>
bool rootpsrs(Ctx<A>& c, GuidanceErasable<A>& g) {
    using namespace lmg::fixedpoint;
    const auto& k = llge<A>();
    const std::array<CoefPtr<A>, 4> pwrTable{coefPtr(g.TABLA0), coefPtr(g.TABLA1), coefPtr(g.TABLA2),
                                             coefPtr(g.TABLA3)};
    const std::array<CoefPtr<A>, 3> derTable{coefPtr(g.DERCOF0), coefPtr(g.DERCOF1), coefPtr(g.DERCOF2)};
    // The table addresses ROOTPSRS keeps in MPAC+3 .. +6: ADRES TABLTTF +3 (EBANK 7) and
    // DERTABLL = ADRES DERCOFN -3 (DERCOFN = MPAC -2), with N-1 and N-2.
    constexpr Word kPwrTableAdres = Word::oct(01565), kDerTableAdres = Word::oct(00147);

    // STORE ENTERING DATA, INITIALIZE ERASABLES
    extend(c);                                      // ROOTPSRS EXTEND
    other(c);                                       //          QXCH RETROOT (RETURN ADRES)
    other(c);                                       //          TS PWRPTR (PWR TABLE POINTER)
    dxchMpacWords(c, 3, kPwrTableAdres, Word::oct(2)); //       DXCH MPAC +3 (PWR TABLE ADRES, N-1)
    other(c);                                       //          CA DERTABLL
    other(c);                                       //          TS DERPTR (DER TABL POINTER)
    tsMpacWord(c, 5, kDerTableAdres);               //          TS MPAC +5 (DER TABL ADRES)
    other(c);                                       //          CCS MPAC +4 (NO POWER SERIES DEGREE 1 OR LESS)
    tsMpacWord(c, 6, Word::oct(1));                 //          TS MPAC +6 (N-2)
    other(c);                                       //          CA ZERO (MODE USED AS ITERATION COUNTER.  MODE
    tsMode(c, Word());                              //          TS MODE  MUST BE POS SO ABS WON'T COMP MPAC+3 ETC.)

    // COMPUTE CRITERION TO STOP ITERATING
    extend(c);                                      //          EXTEND
    const auto guess = dcaMpac<14, u::Cs>(c);       //          DCA MPAC (FETCH ROOT GUESS, KEEPING IT IN MPAC)
    (void)dxch(c, guess, g.ROOTPS);                 //          DXCH ROOTPS (AND IN ROOTPS)
    index(c);                                       //          INDEX MPAC +3 (PWR TABLE ADRES)
    const auto prec = ca(c, g.TABLPREC);            //          CA 5 (PRECROOT TO A)
    shortmp(c, prec);                               //          TC SHORTMP (YIELDS DP PRODUCT IN MPAC)
    usprcadrAbs(c);                                 //          TC USPRCADR / CADR ABS
    // DXCH MPAC: MPAC takes what A, L held after the EXIT back to basic code, and is reloaded
    // with A(N) before anything reads it.
    const auto crit = dxchMpac<14, u::Cs>(c, AccDp<A, 14, u::Cs>{});
    (void)dxch(c, crit, g.DXCRIT);                  //          DXCH DXCRIT (CRITERION)

    // SET UP DER COF TABL
    extend(c);                                      //          EXTEND
    index(c);                                       //          INDEX PWRPTR
    const auto an = dca(c, g.TABLA3);               //          DCA 3
    (void)dxchMpac<24, u::M>(c, an);                //          DXCH MPAC (A(N) TO MPAC)
    auto a = ca(c, countOf<A>(2));                  //          CA MPAC +4 (N-1 TO A)
    if (detail::dercloop<A, -18, MPerCs3>(c, a, g.TABLA2, g.DERCOF2) &&
        detail::dercloop<A, -4, u::MPerCs2>(c, a, g.TABLA1, g.DERCOF1))
        (void)detail::dercloop<A, 10, u::MPerCs>(c, a, g.TABLA0, g.DERCOF0);

    // CONVERGE ON ROOT
    for (;;) {
        extend(c);                                  // ROOTLOOP EXTEND
        const auto root = dca(c, g.ROOTPS);         //          DCA ROOTPS (FETCH CURRENT ROOT)
        (void)dxchMpac<14, u::Cs>(c, root);         //          DXCH MPAC (LEAVE IN MPAC)
        extend(c);                                  //          EXTEND
        other(c, mct::kDca);                        //          DCA MPAC +5 (LOAD A, L WITH DER TABL ADRES, N-2)
        powrsers(c, std::span<const CoefPtr<A>>(derTable)); //  TC POWRSERS (YIELDS DERIVATIVE IN MPAC)
        extend(c);                                  //          EXTEND
        const auto root2 = dca(c, g.ROOTPS);        //          DCA ROOTPS
        const auto deriv = dxchMpac<10, u::MPerCs>(c, root2); // DXCH MPAC (CURRENT ROOT TO MPAC, FETCHING DERIVATIVE)
        dxchBuf(c, deriv);                          //          DXCH BUF (LEAVE DERIVATIVE IN BUF AS DIVISOR)
        extend(c);                                  //          EXTEND
        other(c, mct::kDca);                        //          DCA MPAC +3 (LOAD A, L WITH PWR TABL ADRES, N-1)
        powrsers(c, std::span<const CoefPtr<A>>(pwrTable)); //  TC POWRSERS (YIELDS RESIDUAL IN MPAC)
        usprcadrDdvBddv(c);                         //          TC USPRCADR / CADR DDV/BDDV (YIELDS -DX IN MPAC)
        extend(c);                                  //          EXTEND
        const auto dx = dcsMpac<14, u::Cs>(c);      //          DCS MPAC (FETCH DX, LEAVING -DX IN MPAC)
        das(c, dx, g.ROOTPS);                       //          DAS ROOTPS (CORRECTED ROOT NOW IN ROOTPS)
        usprcadrAbs(c);                             //          TC USPRCADR / CADR ABS (YIELDS ABS(DX) IN MPAC)
        extend(c);                                  //          EXTEND
        const auto mcrit = dcs(c, g.DXCRIT);        //          DCS DXCRIT
        dasMpac(c, mcrit);                          //          DAS MPAC (ABS(DX)-ABS(DXCRIT) IN MPAC)
        auto mode = caMode(c);                      //          CA MODE
        mode = mask(c, mode, k.BIT4);               //          MASK BIT4 (KLUMPP SAYS GIVE UP AFTER EIGHT PASSES)
        if (ccs(c, mode) == 0) {                    //          CCS A
            tcReturn(c);                            // BADROOT  TC RETROOT
            return false;
        }
        incrMode(c);                                //          INCR MODE (INCREMENT ITERATION COUNTER)
        auto t = ccsMpacHigh<14, u::Cs>(c);         //          CCS MPAC (TEST HI ORDER DX)
        if (t.branch == 0) { tcf(c); continue; }    //          TCF ROOTLOOP
        if (t.branch == 2) tcf(c);                  //          TCF ROOTSTOR
        else {
            if (t.branch == 1) tcf(c);              //          TCF TESTLODX (-0 falls into it)
            t = ccsMpacLow<14, u::Cs>(c);           // TESTLODX CCS MPAC +1 (TEST LO ORDER DX)
            if (t.branch == 0) { tcf(c); continue; } //         TCF ROOTLOOP
            if (t.branch != 3) tcf(c);              //          TCF ROOTSTOR (-0 falls into it)
        }
        // ROOTSTOR: A holds CCS's DABS and L the +0 DAS left, into ROOTPS; the root to MPAC.
        const auto newRoot = dxch(c, withZeroL(t.dabs), g.ROOTPS); // ROOTSTOR DXCH ROOTPS
        (void)dxchMpac<14, u::Cs>(c, newRoot);      //          DXCH MPAC
        const auto count = caMode(c);               //          CA MODE
        tsMpacWord(c, 2, count.v.corrected());      //          TS MPAC +2 (STORE SP ITERATION COUNT IN MPAC+2)
        index(c);                                   //          INDEX RETROOT
        tcf(c);                                     //          TCF 2
        return true;
    }
}

/// TDISPSET (pages 825-826), entered by TC TDISPSET: TTFDISP = TTF for Noun 63/64, and
/// TREDES = the redesignation seconds left, which "BECOMES ZERO TWO PASSES BEFORE TCGFAPPR
/// IS REACHED": clamp(whole(-.08 (TCGFAPPR + TTF/8)) - 4, 0, 99) through the two overflow
/// limiters (TREDES is -0 when clamped at zero). With GuidanceErasable::paperCutoff (the paper's
/// variant) it is clamp(whole(-(TENDAPPR + TTF)) - 15, 0, 99): zero from 15 s before P64 ends.
template <class A>
void tdispset(Ctx<A>& c, GuidanceErasable<A>& g) {
    using namespace lmg::fixedpoint;
    const auto& k = llge<A>();
    const auto t = ca(c, hi(g.TTF8));               // TDISPSET CA TTF/8
    extend(c);                                      //          EXTEND
    const auto disp = mp(c, t, k.TSCALINV);         //          MP TSCALINV
    (void)dxch(c, disp, g.TTFDISP);                 //          DXCH TTFDISP
    other(c);                                       //          CA EBANK5 (TREDES BECOMES ZERO TWO PASSES
    other(c);                                       //          TS EBANK   BEFORE TCGFAPPR IS REACHED)
    // The paper's variant (Klumpp 1968, Functional Description: "The commander may steer until
    // about 15 sec prior to the end of the phase, when the computer will stop accepting steering
    // commands") counts down to that cutoff, TENDAPPR + 15 s before the terminus, so that N64's
    // R1, which the commander reads, shows the computer's own limit.
    auto s = ca(c, g.paperCutoff ? g.pad.TENDAPPR : g.appr.TCGF); //  CA TCGFAPPR
    other(c);                                       //          INCR BBANK
    other(c);                                       //          INCR BBANK
    s = ad(c, s, hi(g.TTF8));                       //          AD TTF/8
    extend(c);                                      //          EXTEND
    // MP TREDESCL: the high word is the whole number of seconds (TTF/8 in 8-cs units x -.08).
    auto secs = relabel<14, u::One>(wholePart(mp(c, s, k.TREDESCL)));
    secs = ad(c, secs, g.paperCutoff ? k.MINUS114 : k.MINUS103); //  AD -DEC103
    secs = minZeroThroughL(c, secs);                //          AD NEGMAX / TS L / CS L / AD L
    secs = ad(c, secs, k.PLUS99);                   //          AD +DEC99
    (void)maxZeroInto(c, secs, g.TREDES);           //          AD POSMAX / TS TREDES / CS TREDES / ADS TREDES
    tcReturn(c);                                    //          TC Q
}

/// TTF/8CL (page 807), entered from WHATGUID: the coefficients of the cubic in TTF/8 into
/// TABLTTF, ROOTPSRS from the present TTF/8, and on convergence the new TTF/8 and TDISPSET.
/// TTF/8 is left unchanged when the root finder fails. Reads RGU, VGU and the phase's targets.
template <class A>
Ttf8clOutcome ttf8cl(Ctx<A>& c, GuidanceErasable<A>& g) {
    using namespace lmg::fixedpoint;
    const auto& k = llge<A>();
    const int phase = intOf(g.WCHPHASE);
    auto& t = g.target(phase);
    intpretx(c);                                                  // TTF/8CL TC INTPRETX
    auto m1 = dload(c, indexed(t.JDG2TTF));                       //  DLOAD*
    c.newWord();                                                  //          JDG2TTF,1
    auto m2 = stodl(m1, g.TABLA3, indexed(t.ADG2TTF));            //  STODL*  TABLTTF +6 (A(3) = 8 JDG) / ADG2TTF,1
    auto m3 = stodl(m2, g.TABLA2, component(g.VGU, 2));           //  STODL   TABLTTF +4 (A(2) = 6 ADG) / VGU +4
    auto m4 = dmp(m3, inFixed(k.K3_4DP));                         //  DMP     DAD*
    auto m5 = dad(m4, indexed(t.VDG2TTF));                        //          3/4DP / VDG2TTF,1
    auto m6 = stodl(m5, g.TABLA1, indexed(component(t.RDG, 2)));  //  STODL*  TABLTTF +2 (A(1) = (6 VGU + 18 VDG)/8) / RDG +4,1
    auto m7 = dsu(m6, component(g.RGU, 2));                       //  DSU     DMP
    auto m8 = dmp(m7, inFixed(k.K3_8DP));                         //          RGU +4 / 3/8DP
    (void)store(m8, g.TABLA0);                                    //  STORE   TABLTTF (A(0) = -24 (RGU - RDG)/64)
    exitInterpretive(c);                                          //  EXIT

    auto bit8 = ca(c, k.PRECROOT);                                //  CA BIT8
    (void)ts(c, bit8, g.TABLPREC);                                //  TS TABLTTF +10 (FRACTIONAL PRECISION FOR TTF TO TABLE)
    extend(c);                                                    //  EXTEND
    const auto guess = dca(c, g.TTF8);                            //  DCA TTF/8
    (void)dxchMpac<14, u::Cs>(c, guess);                          //  DXCH MPAC (LOADS TTF/8 (INITIAL GUESS) INTO MPAC)
    other(c);                                                     //  CAF TWO (DEGREE - ONE)
    other(c);                                                     //  TS L
    other(c);                                                     //  CAF TABLTTFL
    tc(c);                                                        //  TC ROOTPSRS (YIELDS TTF/8 IN MPAC)
    if (!rootpsrs(c, g)) {
        index(c);                                                 //  INDEX WCHPHASE
        tcf(c);                                                   //  TCF WHATALM
        tcf(c);                                                   //  WHATALM: TCF 1406P00 / TCF 1406ALM
        return phase < 0 ? Ttf8clOutcome::Alarm1406P00 : Ttf8clOutcome::Alarm1406;
    }
    extend(c);                                                    //  EXTEND (GOOD RETURN)
    const auto root = dcaMpac<14, u::Cs>(c);                      //  DCA MPAC (FETCH TTF/8 KEEPING IT IN MPAC)
    (void)dxch(c, root, g.TTF8);                                  //  DXCH TTF/8 (CORRECTED TTF/8)
    tc(c);                                                        //  TC TDISPSET
    tdispset(c, g);
    return Ttf8clOutcome::Converged;                              //  (CONTINUE TO QUADGUID)
}

} // namespace lmg::programs
