// Erasable memory of the LUNAR LANDING GUIDANCE EQUATIONS (Luminary099, pages 798-828): the
// state TTF/8CL, QUADGUID, AFCCALC, CGCALC, RGVGCALC, REDESIG, TTFINCR and the window and
// display routines read and write. Addresses are Luminary 099's (ERASABLE_ASSIGNMENTS, as
// evaluated for the golden tables, tests/golden/guidance/README.md, and the pad-load list).
// Scales are the listings' ("B(1)" pad loads are SP at the TTF/8 scale, 2^14 cs).
#pragma once

#include <lmg/fixedpoint/arith.hpp>

#include <cstddef>

namespace lmg::programs {

namespace u = lmg::fixedpoint::unit;
using fixedpoint::Word;

/// m/cs^3 (JDG, the jerk target).
using MPerCs3 = u::Div<u::MPerCs2, u::Cs>;
/// 1/cs (WM, the Moon's rotation rate vector).
using PerCs = u::Div<u::One, u::Cs>;

/// One phase's targets, loaded from the pad (RBRFG ... TCGIBRAK, and RAPFG ... TCGIAPPR 034
/// words further: the guidance indexes them with X1 = -TARGTDEX). The `*` words are the
/// TTF/8CL forms: VDG2TTF = 9/4 VDG_z, ADG2TTF = 6 ADG_z, JDG2TTF = 8 JDG_z.
template <class A>
struct TargetSet {
    template <int K, class U> using Sp = typename A::template Sp<K, U>;
    template <int K, class U> using Dp = typename A::template Dp<K, U>;
    template <int K, class U> using Vec = typename A::template Vec<K, U>;

    Vec<24, u::M> RDG;           //!< AGC:RBRFG/RAPFG [2^24 m, guidance frame] (02402/02436)
    Vec<10, u::MPerCs> VDG;      //!< AGC:VBRFG/VAPFG [2^10 m/cs] (02410/02444)
    Vec<-4, u::MPerCs2> ADG;     //!< AGC:ABRFG/AAPFG [2^-4 m/cs^2] (02416/02452)
    Dp<10, u::MPerCs> VDG2TTF;   //!< AGC:VBRFG*/VAPFG* [2^10 m/cs] (02424/02460) 9/4 VDG_z
    Dp<-4, u::MPerCs2> ADG2TTF;  //!< AGC:ABRFG*/AAPFG* [2^-4 m/cs^2] (02426/02462) 6 ADG_z
    Dp<-18, MPerCs3> JDG2TTF;    //!< AGC:JBRFG*/JAPFG* [2^-18 m/cs^3] (02430/02464) 8 JDG_z
    Dp<0, u::One> GAIN;          //!< AGC:GAINBRAK/GAINAPPR [2^0] (02432/02466) CGCALC's "NUMERO MYSTERIOSO"
    Sp<14, u::Cs> TCGF;          //!< AGC:TCGFBRAK/TCGFAPPR [2^14 cs, TTF/8 scale] (02434/02470)
    Sp<14, u::Cs> TCGI;          //!< AGC:TCGIBRAK/TCGIAPPR [2^14 cs, TTF/8 scale] (02435/02471)

    template <class F>
    void visit(F&& f, const char* suffix) {
        // The listing's names differ by phase only in the middle letters (RBRFG, RAPFG).
        const bool brak = suffix[0] == 'B';
        f(brak ? "RBRFG" : "RAPFG", RDG);
        f(brak ? "VBRFG" : "VAPFG", VDG);
        f(brak ? "ABRFG" : "AAPFG", ADG);
        f(brak ? "VBRFG*" : "VAPFG*", VDG2TTF);
        f(brak ? "ABRFG*" : "AAPFG*", ADG2TTF);
        f(brak ? "JBRFG*" : "JAPFG*", JDG2TTF);
        f(brak ? "GAINBRAK" : "GAINAPPR", GAIN);
        f(brak ? "TCGFBRAK" : "TCGFAPPR", TCGF);
        f(brak ? "TCGIBRAK" : "TCGIAPPR", TCGI);
    }
};

/// The five consecutive "B(1)" pad loads from ZOOMTIME (03422). Their adjacency matters to the
/// flight code: EXTLOGIC's INDEX WCHPHASE / CA TENDBRAK reads ZOOMTIME in IGNALG (WCHPHASE =
/// -1), and EXGSUB's VXSC ZOOMTIME reads ZOOMTIME and TENDBRAK as one DP.
template <class A>
struct TimePad {
    template <int K, class U> using Sp = typename A::template Sp<K, U>;

    Sp<14, u::Cs> ZOOMTIME; //!< AGC:ZOOMTIME [2^14 cs] (03422) time of the DPS throttle-up command
    Sp<14, u::Cs> TENDBRAK; //!< AGC:TENDBRAK [2^14 cs] (03423) landing phase switching criterion, P63
    Sp<14, u::Cs> TENDAPPR; //!< AGC:TENDAPPR [2^14 cs] (03424) landing phase switching criterion, P64
    Sp<14, u::Cs> DELTTFAP; //!< AGC:DELTTFAP [2^14 cs] (03425) added to TTF/8 from P63 to P64
    Sp<14, u::Cs> LEADTIME; //!< AGC:LEADTIME [2^14 cs] (03426) how far guidance is projected forward (< 0)

    /// INDEX WCHPHASE / CA TENDBRAK: ZOOMTIME, TENDBRAK or TENDAPPR for WCHPHASE -1, 0, 1.
    const Sp<14, u::Cs>& tendFor(int wchphase) const {
        LMG_ASSERT(wchphase >= -1 && wchphase <= 1, wchphase);
        return wchphase < 0 ? ZOOMTIME : (wchphase == 0 ? TENDBRAK : TENDAPPR);
    }
};

/// The LUNAR LANDING GUIDANCE EQUATIONS' own erasable.
template <class A>
struct GuidanceErasable {
    template <int K, class U> using Sp = typename A::template Sp<K, U>;
    template <int K, class U> using Dp = typename A::template Dp<K, U>;
    template <int K, class U> using Vec = typename A::template Vec<K, U>;
    template <int K, class U> using Mat = typename A::template Mat<K, U>;

    // ---- Phase and pass control ----
    Sp<14, u::One> WCHPHASE; //!< AGC:WCHPHASE [integer] (01351) -1 IGNALG, 0 BRAKQUAD, 1 APPRQUAD, 2 VERTICAL
    Sp<14, u::One> WCHPHOLD; //!< AGC:WCHPHOLD [integer] the phase of this pass (phase switching)
    Sp<14, u::One> FLPASS0;  //!< AGC:FLPASS0 [integer] passes since the phase began (0: first pass)
    Sp<14, u::One> WCHVERT;  //!< AGC:WCHVERT [integer] VERTGUID: < 0 P65, +0 P66, > 0 P67
    Sp<14, u::One> NGUIDSUB; //!< AGC:NGUIDSUB [integer] GUIDSUB passes left in the ignition algorithm
    Sp<14, u::One> NIGNLOOP; //!< AGC:NIGNLOOP [integer] ignition-algorithm iterations left (alarm 1412 at 0)

    // ---- Time to go ----
    Dp<14, u::Cs> TTF8;     //!< AGC:TTF/8 [2^14 cs] (03642) time to go / 8 (TTF at 2^17 cs), negative
    Dp<14, u::Cs> TTF8TMP;  //!< AGC:TTF/8TMP [2^14 cs] TTF/8 being updated (restart protection)
    Dp<28, u::Cs> TPIP;     //!< AGC:TPIP [2^28 cs] PIPTIME1 of this pass
    Dp<28, u::Cs> TPIPOLD;  //!< AGC:TPIPOLD [2^28 cs] TPIP of the last pass
    Dp<28, u::Cs> TTFDISP;  //!< AGC:TTFDISP [2^28 cs] (03475) TTF for Noun 63/64
    TimePad<A> pad;

    // ---- The landing site ----
    Vec<24, u::M> LAND;     //!< AGC:LAND [2^24 m, SM] (03634) the landing site
    Dp<24, u::M> absLAND;   //!< AGC:/LAND/ [2^24 m] (02332) the site's radius
    Vec<24, u::M> LANDTEMP; //!< AGC:LANDTEMP [2^24 m, SM] (03544) the new site before it replaces LAND
    Vec<24, u::M> DLAND;    //!< AGC:DLAND [2^24 m, SM] Noun 69 site correction (Luminary 116)
    Vec<-17, PerCs> WM;     //!< AGC:WM [2^-17 /cs, SM] (02324) the Moon's rotation, R x WM at 2^7 m/cs

    // ---- State in guidance coordinates (RGVGCALC) ----
    Mat<1, u::One> CG;          //!< AGC:CG [half-unit rows] (02602) guidance axes in SM
    Vec<24, u::M> RGU;          //!< AGC:RGU [2^24 m, guidance] (02636) CG (R - LAND)
    Vec<10, u::MPerCs> VGU;     //!< AGC:VGU [2^10 m/cs, guidance] (03626) CG (V + R x WM)
    Vec<9, u::MPerCs> ANGTERM;  //!< AGC:ANGTERM [2^9 m/cs, SM] (02264) V + R x WM
    Dp<7, u::MPerCs> VHORIZ;    //!< AGC:VHORIZ [2^7 m/cs] (02262) horizontal velocity (Noun 60)
    Dp<24, u::M> RANGEDSP;      //!< AGC:RANGEDSP [2^24 m] (02624) slant range to the site

    // ---- The guidance command ----
    Vec<-4, u::MPerCs2> UNFC2;  //!< AGC:UNFC/2 [2^-4 m/cs^2, SM] (03253) thrust acceleration command
    Dp<-4, u::MPerCs2> AFC;     //!< AGC:/AFC/ [2^-4 m/cs^2] (03463) its magnitude, for THROTTLE
    Vec<1, u::One> UNWC2;       //!< AGC:UNWC/2 [half-unit, SM] window pointing command (EXBRAK, EXNORM)

    // ---- TTF/8CL's power series and ROOTPSRS's work words ----
    Dp<24, u::M> TABLA0;        //!< AGC:TABLTTF [2^24 m] (03562) A(0) = 3/8 (RDG_z - RGU_z)
    Dp<10, u::MPerCs> TABLA1;   //!< AGC:TABLTTF +2 [2^10 m/cs] (03564) A(1) = 3/4 VGU_z + VDG2TTF
    Dp<-4, u::MPerCs2> TABLA2;  //!< AGC:TABLTTF +4 [2^-4 m/cs^2] (03566) A(2) = ADG2TTF
    Dp<-18, MPerCs3> TABLA3;    //!< AGC:TABLTTF +6 [2^-18 m/cs^3] (03570) A(3) = JDG2TTF
    Sp<0, u::One> TABLPREC;     //!< AGC:TABLTTF +10 [2^0] (03572) PRECROOT, BIT8: |dx| stop as a fraction of the guess
    // ROOTPSRS keeps these in unswitched temporaries (ERASABLE_ASSIGNMENTS): the derivative
    // table at MPAC-6 .. MPAC-1, ROOTPS and DXCRIT in the Interpreter's VBUF +4 and VBUF +2.
    // Nothing the flight code reads between passes lives there, so they are fields here.
    Dp<10, u::MPerCs> DERCOF0;  //!< AGC:DERCOF-4 [2^10 m/cs] (MPAC-6) derivative table: 1 x A(1)
    Dp<-4, u::MPerCs2> DERCOF1; //!< AGC:DERCOF-2 [2^-4 m/cs^2] (MPAC-4) 2 x A(2)
    Dp<-18, MPerCs3> DERCOF2;   //!< AGC:DERCOFN [2^-18 m/cs^3] (MPAC-2) 3 x A(3)
    Dp<14, u::Cs> ROOTPS;       //!< AGC:ROOTPS [2^14 cs] (VBUF+4) the root being refined
    Dp<14, u::Cs> DXCRIT;       //!< AGC:DXCRIT [2^14 cs] (VBUF+2) |guess| x PRECROOT

    // ---- Displays ----
    Sp<14, u::One> TREDES;      //!< AGC:TREDES [integer s] (03666) redesignation seconds left (0-99)
    /// Not flight software: the mission's `redesignation = "paper"` (Klumpp 1968). TDISPSET then
    /// counts TREDES down to the paper's steering cutoff, 15 s before the end of the phase
    /// (TTF = -TENDAPPR), instead of to two passes before TCGFAPPR; PITFALL takes no count once
    /// TREDES is zero.
    bool paperCutoff = false;
    Sp<14, u::One> LOOKANGL;    //!< AGC:LOOKANGL [integer deg] (03667) LPD angle

    // ---- Redesignation (the RUPT10 counts and this pass's increments) ----
    // Radians used as small-angle factors of the half-unit line of sight (REDESIG adds
    // AZINCR x YNB to it): dimensionless here, so the unit is One.
    Sp<0, u::One> ELINCR1;      //!< AGC:ELINCR1 [2^0 rad] (01267) elevation clicks x ELEACH since the last pass
    Sp<0, u::One> AZINCR1;      //!< AGC:AZINCR1 [2^0 rad] (01266) azimuth clicks x AZEACH
    Dp<0, u::One> ELINCR;       //!< AGC:ELINCR [2^0 rad] (03554) this pass's elevation increment
    Dp<0, u::One> AZINCR;       //!< AGC:AZINCR [2^0 rad] (03556) this pass's azimuth increment

    // ---- P65 and the ignition algorithm ----
    Vec<10, u::MPerCs> V2FG;    //!< AGC:V2FG [2^10 m/cs, guidance] desired velocity for P65
    Dp<14, u::Cs> TAUVERT;      //!< AGC:TAUVERT [2^14 cs] time constant of P65's velocity nulling
    Vec<5, u::MPerCs> VATT1;    //!< AGC:VATT1 [2^5 m/cs, reference] integrated velocity (IGNALG)
    Dp<-8, u::MPerCs2> TRIMACCL; //!< AGC:TRIMACCL [2^-8 m/cs^2] acceleration during the trim phase (2DEC* ... B+8*)

    // ---- The pad targets ----
    TargetSet<A> brak;          //!< RBRFG ... TCGIBRAK (WCHPHASE 0 and -1)
    TargetSet<A> appr;          //!< RAPFG ... TCGIAPPR (WCHPHASE 1)

    /// X1-indexed target access: the set TARGTDEX selects for WCHPHASE -1, 0 (BRAKQUAD) or 1.
    TargetSet<A>& target(int wchphase) {
        LMG_ASSERT(wchphase >= -1 && wchphase <= 1, wchphase);
        return wchphase <= 0 ? brak : appr;
    }
    const TargetSet<A>& target(int wchphase) const {
        LMG_ASSERT(wchphase >= -1 && wchphase <= 1, wchphase);
        return wchphase <= 0 ? brak : appr;
    }

    /// Every field by its Luminary name.
    template <class F>
    void visit(F&& f) {
        f("WCHPHASE", WCHPHASE);
        f("WCHPHOLD", WCHPHOLD);
        f("FLPASS0", FLPASS0);
        f("WCHVERT", WCHVERT);
        f("NGUIDSUB", NGUIDSUB);
        f("NIGNLOOP", NIGNLOOP);
        f("TTF/8", TTF8);
        f("TTF/8TMP", TTF8TMP);
        f("TPIP", TPIP);
        f("TPIPOLD", TPIPOLD);
        f("TTFDISP", TTFDISP);
        f("ZOOMTIME", pad.ZOOMTIME);
        f("TENDBRAK", pad.TENDBRAK);
        f("TENDAPPR", pad.TENDAPPR);
        f("DELTTFAP", pad.DELTTFAP);
        f("LEADTIME", pad.LEADTIME);
        f("LAND", LAND);
        f("/LAND/", absLAND);
        f("LANDTEMP", LANDTEMP);
        f("DLAND", DLAND);
        f("WM", WM);
        f("CG", CG);
        f("RGU", RGU);
        f("VGU", VGU);
        f("ANGTERM", ANGTERM);
        f("VHORIZ", VHORIZ);
        f("RANGEDSP", RANGEDSP);
        f("UNFC/2", UNFC2);
        f("/AFC/", AFC);
        f("UNWC/2", UNWC2);
        f("TABLTTF", TABLA0);
        f("TABLTTF+2", TABLA1);
        f("TABLTTF+4", TABLA2);
        f("TABLTTF+6", TABLA3);
        f("TABLTTF+10", TABLPREC);
        f("DERCOFN-4", DERCOF0);
        f("DERCOFN-2", DERCOF1);
        f("DERCOFN", DERCOF2);
        f("ROOTPS", ROOTPS);
        f("DXCRIT", DXCRIT);
        f("TREDES", TREDES);
        f("LOOKANGL", LOOKANGL);
        f("ELINCR1", ELINCR1);
        f("AZINCR1", AZINCR1);
        f("ELINCR", ELINCR);
        f("AZINCR", AZINCR);
        f("V2FG", V2FG);
        f("TAUVERT", TAUVERT);
        f("VATT1", VATT1);
        f("TRIMACCL", TRIMACCL);
        brak.visit(f, "BRAK");
        appr.visit(f, "APPR");
    }
};

/// The flag words the guidance reads and writes (FLAGWORD_ASSIGNMENTS). Bit patterns: the
/// same words in both arithmetics.
struct FlagErasable {
    Word FLAGWRD6; //!< AGC:FLAGWRD6 [bits] (00102) REDFLAG bit 6

    template <class F>
    void visit(F&& f) {
        f("FLAGWRD6", FLAGWRD6);
    }
};

/// FLAGWRD6 of whichever flag-word holder a routine is given (FlagErasable here, FlagWords in
/// flight: erasable_flags.hpp has its overload).
inline Word& flagwrd6(FlagErasable& f) { return f.FLAGWRD6; }
inline const Word& flagwrd6(const FlagErasable& f) { return f.FLAGWRD6; }

/// Flag bits (FLAGWORD_ASSIGNMENTS).
namespace flags {
inline constexpr Word REDFLBIT = Word::oct(000040); //!< REDFLAG, FLAGWRD6 bit 6: redesignation enabled
} // namespace flags

} // namespace lmg::programs
