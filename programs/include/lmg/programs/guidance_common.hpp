// What the LUNAR LANDING GUIDANCE EQUATIONS' routines share: the constants of pages 826-827
// (and LANDCNST in bank 22), and the "trashy little subroutines" INTPRETX and FASTCHNG.
#pragma once

#include <lmg/fixedpoint/arith.hpp>
#include <lmg/programs/erasable_guidance.hpp>

#include <cmath>

namespace lmg::programs {

namespace fx = lmg::fixedpoint;
namespace fp = lmg::fixedpoint;
using fx::ropeDp;
using fx::ropeFrac;
using fx::ropeSp;
using fx::ropeVec;

template <class A>
using Ctx = typename A::Context;

/// YUL's DEC of a fraction as the word the rope holds (pad words set by hand: DEC .35).
constexpr Word dec(double x) { return fx::yulDec(x); }

/// The integer an SP count holds (WCHPHASE, FLPASS0, TREDES ...).
template <int K, class U>
int intOf(const fx::Sp<K, U>& x) {
    static_assert(K == 14, "an SP integer count is read at 2^14");
    return x.w.toInt();
}
template <int K, class U>
int intOf(const fx::Real<K, U>& x) {
    static_assert(K == 14, "an SP integer count is read at 2^14");
    return static_cast<int>(std::lround(x.f * 16384.0));
}
/// The SP count holding the integer n.
template <class A>
typename A::template Sp<14, u::One> countOf(int n) {
    return fx::wordValue<A, 14, u::One>(Word::fromInt(n));
}

/// The Luminary 099 constants the landing guidance uses, as YUL assembled them (fixed) or as
/// the listing writes them (the twin). The SPARCSIN polynomial is the rope's own words.
template <class A>
struct LlgeConstants {
    template <int K, class U> using Sp = typename A::template Sp<K, U>;
    template <int K, class U> using Dp = typename A::template Dp<K, U>;
    template <int K, class U> using Vec = typename A::template Vec<K, U>;

    // LANDCNST (bank 22, page 827)
    Dp<12, u::KgMPerCs2> HIGHESTF = fx::dec2Const<A, 12, u::KgMPerCs2>(4.34546769); //!< 2DEC 4.34546769 B-12
    Dp<11, u::Cs> GSCALE = fx::dec2Const<A, 11, u::Cs>(100);                        //!< 2DEC 100 B-11
    Dp<0, u::One> K3_8DP = fx::dec2Const<A, 0, u::One>(.375);                      //!< 3/8DP 2DEC .375
    Dp<0, u::One> K3_4DP = fx::dec2Const<A, 0, u::One>(.750);                      //!< 3/4DP 2DEC .750
    Dp<1, u::One> DEPRCRIT = fx::dec2Const<A, 1, u::One>(-.02);                    //!< 2DEC -.02 B-1

    // F2DPS*31 (page 827)
    Sp<14, u::One> TSCALINV = fx::octConst<A, 14, u::One>(000010);     //!< = BIT4: TTF/8 x 8, TTFDISP at 2^28 cs
    Sp<14, u::One> MINUS103 = fx::decConst<A, 14, u::One>(-103);       //!< -DEC103
    Sp<14, u::One> PLUS99 = fx::decConst<A, 14, u::One>(+99);          //!< +DEC99
    /// Not in the listing: the paper variant's TDISPSET (Klumpp 1968) stops 15 s before the phase
    /// ends, so it takes 15 where Luminary's -DEC103 / +DEC99 take 4 (two passes).
    Sp<14, u::One> MINUS114 = fx::decConst<A, 14, u::One>(-114);
    Sp<0, u::One> TREDESCL = fx::decConst<A, 0, u::One>(-.08);         //!< DEC -.08
    Sp<14, u::One> DEG180 = fx::decConst<A, 14, u::One>(+180);         //!< 180DEGS DEC +180
    Sp<-1, u::Rev> HALFDEG = fx::decConst<A, -1, u::Rev>(.00278 / 2);  //!< 1/2DEG DEC +.00278 (scaled at pi rad)
    Sp<3, u::One> PROJMAX = fx::decConst<A, 3, u::One>(.42262);        //!< DEC .42262 B-3, sin 25 deg / 8
    Sp<3, u::One> PROJMIN = fx::decConst<A, 3, u::One>(.25882);        //!< DEC .25882 B-3, sin 15 deg / 8

    // FIXED-FIXED CONSTANT POOL
    Sp<0, u::One> PRECROOT = fx::octConst<A, 0, u::One>(000200);       //!< BIT8, TTF/8CL's ROOTPSRS precision
    Sp<0, u::One> POSMAX = fx::octConst<A, 0, u::One>(037777);
    Sp<0, u::One> NEGMAX = fx::octConst<A, 0, u::One>(040000);
    Sp<14, u::One> ONE = countOf<A>(1);
    Sp<14, u::One> TWO = countOf<A>(2);
    Word BIT4 = Word::oct(000010);
    Word BIT12 = Word::oct(004000);

    // SPARCSIN (rope bank 30, 3673-3726): arcsine / pi of x = sin, as (x/2) P(x^2), P a quartic
    // in x^2 with these coefficients (C1 the constant term). Words read from the Luminary 099
    // rope; the listing page holding SPARCSIN was not located, so the names are ours.
    Sp<-2, u::Rev> ASIN_C1 = fx::octConst<A, -2, u::Rev>(024406);
    Sp<-2, u::Rev> ASIN_C3 = fx::octConst<A, -2, u::Rev>(000660);
    Sp<-2, u::Rev> ASIN_C5 = fx::octConst<A, -2, u::Rev>(016204);
    Sp<-2, u::Rev> ASIN_C7 = fx::octConst<A, -2, u::Rev>(050744);
    Sp<-2, u::Rev> ASIN_C9 = fx::octConst<A, -2, u::Rev>(020315);
    // LIMITS (fixed-fixed 4734): INDEX A / CS LIMITS after a TS overflow skip (A = +-1) reads
    // LIMITS +1 or LIMITS -1, so the result saturates to +-POSMAX.
    Sp<0, u::One> LIMITS_P1 = fx::octConst<A, 0, u::One>(040000);      //!< LIMITS +1 (4735)
    Sp<0, u::One> LIMITS_M1 = fx::octConst<A, 0, u::One>(037777);      //!< LIMITS -1 (4733)
};

template <class A>
const LlgeConstants<A>& llge() {
    static const LlgeConstants<A> k;
    return k;
}

/// SPARCSIN, entered at SPARCSIN -1 by BANKCALL with A = sin x at 2^1 (what DOUBLE made of the
/// DOT's sin/4): arcsin(sin x)/pi in A, "scaled at pi" (2^-1 rev). Transcribed from the
/// Luminary 099 rope, bank 30 words 3672-3726 (the CADR at RGVGCALC's BANKCALL, 31,3052, is
/// 61672); the listing page holding it was not found, so the labels are descriptive:
///     -1  DOUBLE                       +4  EXTEND / SQUARE / TS SQ
///         TS SR         (overflow:         EXTEND / MP C9 / AD C7
///         TCF +4         INDEX A /         EXTEND / MP SQ / AD C5   (three times, C5 C3 C1)
///                        CS LIMITS /       EXTEND / MP SR
///                        TS SR)            TC Q
/// i.e. (x/2)(C1 + C3 x^2 + C5 x^4 + C7 x^6 + C9 x^8) with SR's right shift giving the x/2.
/// The polynomial loses accuracy toward 90 degrees (81.15 degrees gives 78.8, 10 degrees
/// 10.036). Charges from SPARCSIN -1 to its TC Q. Called by RGVGCALC (LOOKANGL) and FINDCDUW's
/// ARCTRGSP, which want different things of the twin:
///  * `TwinArcsine::Polynomial` (LOOKANGL): the twin evaluates the same polynomial, the flight
///    code's own error kept in both arithmetics (the display shows the polynomial's degrees);
///  * `TwinArcsine::Ideal` (ARCTRGSP): the twin runs the same instructions for their MCT and
///    takes the arcsine the polynomial stands for (fp::idealArcsin), so that the twin's attitude
///    commands are the geometry's gimbal angles.
enum class TwinArcsine : std::uint8_t { Polynomial, Ideal };
template <class A>
fx::Acc<A, -1, u::Rev> sparcsin(Ctx<A>& c, fx::Acc<A, 1, u::One> sinx, TwinArcsine twin = TwinArcsine::Polynomial) {
    using namespace lmg::fixedpoint;
    const auto& k = llge<A>();
    typename A::template Sp<1, u::One> sr;                    // SR (the shift-right editing register)
    typename A::template Sp<0, u::One> sq;                    // the square (erasable 0141)
    auto x = doublTo(c, sinx);                                // SPARCSIN -1 DOUBLE
    if (tsSr(c, x, sr)) {                                     // SPARCSIN    TS SR
        index(c);                                             //             INDEX A
        x = cs(c, positive(x) ? k.LIMITS_P1 : k.LIMITS_M1);  //             CS LIMITS (+-POSMAX)
        (void)tsSr(c, x, sr);                                 //             TS SR
    } else {
        tcf(c);                                               //             TCF +4
    }
    extend(c);                                                // +4          EXTEND
    auto s = highPart(square(c, x));                          //             SQUARE
    (void)ts(c, s, sq);                                       //             TS SQ
    extend(c);                                                //             EXTEND
    auto p = highPart(mp(c, s, k.ASIN_C9));                   //             MP C9
    p = ad(c, p, k.ASIN_C7);                                  //             AD C7
    extend(c);
    p = highPart(mp(c, p, sq));                               //             MP SQ
    p = ad(c, p, k.ASIN_C5);                                  //             AD C5
    extend(c);
    p = highPart(mp(c, p, sq));
    p = ad(c, p, k.ASIN_C3);
    extend(c);
    p = highPart(mp(c, p, sq));
    p = ad(c, p, k.ASIN_C1);
    extend(c);
    const auto r = highPart(mpSr(c, p, sr));                  //             MP SR
    tcReturn(c);                                              //             TC Q
    return twin == TwinArcsine::Ideal ? idealArcsin(sinx, r) : r;
}

/// A zero DP or vector constant (ZEROVECS in fixed memory) at the type the code needs.
template <class T>
const T& zeroConst() {
    static const T z{};
    return z;
}

/// FASTCHNG (page 826), after the caller's TC FASTCHNG: the specialized PHASCHNG that records
/// the restart point of group 3 (CA EBANK3, XCH EBANK, DXCH L, TS PHSNAME3, LXCH EBANK, TC A).
/// The restart machinery belongs to the job; here its cost.
template <class C>
void fastchng(C& c) {
    c.charge(2 + 2 + 3 + 2 + 2 + 2);
}

/// TC INTPRETX (page 825): INDEX WCHPHASE, CS TARGTDEX, INDEX FIXLOC, TS X1 (X1 = -TARGTDEX, so
/// that `RDG,1` addresses the phase's targets), TCF INTPRET.
template <class C>
void intpretx(C& c) {
    c.charge(2 + 2 + 2 + 2 + 1);
    fx::intpret(c);
}

/// TC CHECKMM / DEC mm (beside NEWMODEX, Luminary099): is the major mode mm? (INDEX Q / CS 0 /
/// AD MODREG / EXTEND / BZF Q+2 / TCF Q+1: back to the caller's +2 or, on a match, +3.)
template <class C>
bool checkmm(C& c, Word modreg, int mm) {
    fx::tc(c);                                   // TC CHECKMM
    fx::index(c);                                // CHECKMM INDEX Q
    auto a = fx::csBits(c, Word::fromInt(mm));   //         CS 0 (the DEC mm)
    a = fx::adBits(c, a, modreg);                //         AD MODREG
    fx::extend(c);                               //         EXTEND
    const bool match = fx::bzf(c, a);            //         BZF Q+2
    fx::tcReturn(c);                             //         (TCF Q+1, or the word at Q+2)
    return match;
}

/// MCT of the inter-bank calls (INTER-BANK_COMMUNICATION.agc): TC BANKCALL .. TC 10000 into
/// the routine (the same for IBNKCALL), the way back through SWRETURN (after the routine's own
/// TC Q), TC POSTJUMP .. TCF 10000.
inline constexpr fx::Mct kBankcallMct = 1 + 23, kSwreturnMct = 8, kPostjumpMct = 16;

/// TC BANKCALL with its CADR, and the SWRETURN that brings the called routine's TC Q back:
/// the cost around a BANKCALLed routine.
template <class C>
void bankcallIn(C& c) { c.charge(kBankcallMct); }
template <class C>
void bankcallOut(C& c) { c.charge(kSwreturnMct); }

} // namespace lmg::programs
