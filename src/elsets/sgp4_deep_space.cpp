// SDP4 deep-space terms. Equations of STR#3 section 10 in the arrangement
// and with the corrections of Rev06 (appendix B: dscom, dsinit, dspace,
// dpper). Names follow the report so that each line can be checked there.
#include "elsets/sgp4_deep_space.hpp"

#include <cmath>
#include <numbers>

#include "elsets/sgp4_constants.hpp"

namespace swarmprop::detail {
namespace {

using wgs72::two_pi;
constexpr double pi = std::numbers::pi;

// Solar and lunar constants of STR#3 section 10: eccentricities, mean
// motions (rad/min) and the c1 coefficients (n^2 mass ratios).
constexpr double zes = 0.01675, zel = 0.05490;
constexpr double zns = 1.19459e-5, znl = 1.5835218e-4;
constexpr double c1ss = 2.9864797e-6, c1l = 4.7968065e-7;
// The ecliptic's obliquity and the Sun's argument of perigee in STR#3.
constexpr double zsinis = 0.39785416, zcosis = 0.91744867;
constexpr double zcosgs = 0.1945905, zsings = -0.98088458;
// Earth's rotation rate, rad/min (STR#3 "THDT").
constexpr double rptim = 4.37526908801129966e-3;

// One body's (Sun's or Moon's) contribution to the z and s coefficients.
struct body_terms {
    double s1, s2, s3, s4, s5, s6, s7;
    double z1, z2, z3, z11, z12, z13, z21, z22, z23, z31, z32, z33;
};

body_terms body_coefficients(double zcosg, double zsing, double zcosi, double zsini, double zcosh, double zsinh,
                             double cc, double xnoi, double cosim, double sinim, double cosomm, double sinomm,
                             double em, double emsq, double betasq, double rtemsq) {
    // Direction cosines of the body's orbit in the satellite's orbital frame.
    const double a1 = zcosg * zcosh + zsing * zcosi * zsinh;
    const double a3 = -zsing * zcosh + zcosg * zcosi * zsinh;
    const double a7 = -zcosg * zsinh + zsing * zcosi * zcosh;
    const double a8 = zsing * zsini;
    const double a9 = zsing * zsinh + zcosg * zcosi * zcosh;
    const double a10 = zcosg * zsini;
    const double a2 = cosim * a7 + sinim * a8;
    const double a4 = cosim * a9 + sinim * a10;
    const double a5 = -sinim * a7 + cosim * a8;
    const double a6 = -sinim * a9 + cosim * a10;

    const double x1 = a1 * cosomm + a2 * sinomm;
    const double x2 = a3 * cosomm + a4 * sinomm;
    const double x3 = -a1 * sinomm + a2 * cosomm;
    const double x4 = -a3 * sinomm + a4 * cosomm;
    const double x5 = a5 * sinomm;
    const double x6 = a6 * sinomm;
    const double x7 = a5 * cosomm;
    const double x8 = a6 * cosomm;

    body_terms b{};
    b.z31 = 12.0 * x1 * x1 - 3.0 * x3 * x3;
    b.z32 = 24.0 * x1 * x2 - 6.0 * x3 * x4;
    b.z33 = 12.0 * x2 * x2 - 3.0 * x4 * x4;
    b.z1 = 3.0 * (a1 * a1 + a2 * a2) + b.z31 * emsq;
    b.z2 = 6.0 * (a1 * a3 + a2 * a4) + b.z32 * emsq;
    b.z3 = 3.0 * (a3 * a3 + a4 * a4) + b.z33 * emsq;
    b.z11 = -6.0 * a1 * a5 + emsq * (-24.0 * x1 * x7 - 6.0 * x3 * x5);
    b.z12 = -6.0 * (a1 * a6 + a3 * a5) + emsq * (-24.0 * (x2 * x7 + x1 * x8) - 6.0 * (x3 * x6 + x4 * x5));
    b.z13 = -6.0 * a3 * a6 + emsq * (-24.0 * x2 * x8 - 6.0 * x4 * x6);
    b.z21 = 6.0 * a2 * a5 + emsq * (24.0 * x1 * x5 - 6.0 * x3 * x7);
    b.z22 = 6.0 * (a4 * a5 + a2 * a6) + emsq * (24.0 * (x2 * x5 + x1 * x6) - 6.0 * (x4 * x7 + x3 * x8));
    b.z23 = 6.0 * a4 * a6 + emsq * (24.0 * x2 * x6 - 6.0 * x4 * x8);
    b.z1 = b.z1 + b.z1 + betasq * b.z31;
    b.z2 = b.z2 + b.z2 + betasq * b.z32;
    b.z3 = b.z3 + b.z3 + betasq * b.z33;
    b.s3 = cc * xnoi;
    b.s2 = -0.5 * b.s3 / rtemsq;
    b.s4 = b.s3 * rtemsq;
    b.s1 = -15.0 * em * b.s4;
    b.s5 = x1 * x3 + x2 * x4;
    b.s6 = x2 * x3 + x1 * x4;
    b.s7 = x2 * x4 - x1 * x3;
    return b;
}

// The body's long-period periodic coefficients from its s and z terms;
// `ze`: its orbit's eccentricity.
body_periodics periodic_coefficients(const body_terms& b, double ze, double emsq, double mean_anomaly) {
    body_periodics p{};
    p.e2 = 2.0 * b.s1 * b.s6;
    p.e3 = 2.0 * b.s1 * b.s7;
    p.i2 = 2.0 * b.s2 * b.z12;
    p.i3 = 2.0 * b.s2 * (b.z13 - b.z11);
    p.l2 = -2.0 * b.s3 * b.z2;
    p.l3 = -2.0 * b.s3 * (b.z3 - b.z1);
    p.l4 = -2.0 * b.s3 * (-21.0 - 9.0 * emsq) * ze;
    p.gh2 = 2.0 * b.s4 * b.z32;
    p.gh3 = 2.0 * b.s4 * (b.z33 - b.z31);
    p.gh4 = -18.0 * b.s4 * ze;
    p.h2 = -2.0 * b.s2 * b.z22;
    p.h3 = -2.0 * b.s2 * (b.z23 - b.z21);
    p.mean_anomaly = mean_anomaly;
    return p;
}

// One body's long-period periodic changes (STR#3: pe, pinc, pl, pgh, ph) at
// t minutes; `zn`, `ze`: the body's mean motion and eccentricity.
struct periodic_sums {
    double e, i, l, gh, h;
};

periodic_sums periodics_at(const body_periodics& p, double zn, double ze, double t) {
    const double zm = p.mean_anomaly + zn * t;
    const double zf = zm + 2.0 * ze * std::sin(zm);
    const double sinzf = std::sin(zf);
    const double f2 = 0.5 * sinzf * sinzf - 0.25;
    const double f3 = -0.5 * sinzf * std::cos(zf);
    return {p.e2 * f2 + p.e3 * f3, p.i2 * f2 + p.i3 * f3, p.l2 * f2 + p.l3 * f3 + p.l4 * sinzf,
            p.gh2 * f2 + p.gh3 * f3 + p.gh4 * sinzf, p.h2 * f2 + p.h3 * f3};
}

}  // namespace

lunisolar_geometry lunisolar_terms(double epoch_1950, double ecco, double argpo, double inclo, double nodeo,
                                   double no, sgp4_deep_space& ds) {
    const double snodm = std::sin(nodeo), cnodm = std::cos(nodeo);
    const double sinomm = std::sin(argpo), cosomm = std::cos(argpo);
    const double sinim = std::sin(inclo), cosim = std::cos(inclo);
    const double em = ecco;
    const double emsq = em * em;
    const double betasq = 1.0 - emsq;
    const double rtemsq = std::sqrt(betasq);

    // The Moon's node and orbit orientation at the epoch (STR#3 section 10;
    // day counted from 1900 Jan 0.5).
    const double day = epoch_1950 + 18261.5;
    const double xnodce = std::fmod(4.5236020 - 9.2422029e-4 * day, two_pi);
    const double stem = std::sin(xnodce), ctem = std::cos(xnodce);
    const double zcosil = 0.91375164 - 0.03568096 * ctem;
    const double zsinil = std::sqrt(1.0 - zcosil * zcosil);
    const double zsinhl = 0.089683511 * stem / zsinil;
    const double zcoshl = std::sqrt(1.0 - zsinhl * zsinhl);
    const double gam = 5.8351514 + 0.0019443680 * day;
    double zx = 0.39785416 * stem / zsinil;
    const double zy = zcoshl * ctem + 0.91744867 * zsinhl * stem;
    zx = std::atan2(zx, zy);
    zx = gam + zx - xnodce;
    const double zcosgl = std::cos(zx), zsingl = std::sin(zx);

    const double xnoi = 1.0 / no;
    const body_terms sun = body_coefficients(zcosgs, zsings, zcosis, zsinis, cnodm, snodm, c1ss, xnoi, cosim, sinim,
                                             cosomm, sinomm, em, emsq, betasq, rtemsq);
    const double zcosh = zcoshl * cnodm + zsinhl * snodm;
    const double zsinh = snodm * zcoshl - cnodm * zsinhl;
    const body_terms moon = body_coefficients(zcosgl, zsingl, zcosil, zsinil, zcosh, zsinh, c1l, xnoi, cosim, sinim,
                                              cosomm, sinomm, em, emsq, betasq, rtemsq);

    // Long-period periodic coefficients (STR#3 section 10, dpper's inputs).
    ds.sun = periodic_coefficients(sun, zes, emsq, std::fmod(6.2565837 + 0.017201977 * day, two_pi));
    ds.moon = periodic_coefficients(moon, zel, emsq, std::fmod(4.7199672 + 0.22997150 * day - gam, two_pi));

    lunisolar_geometry g{};
    g.sinim = sinim;
    g.cosim = cosim;
    g.emsq = emsq;
    g.s1 = moon.s1, g.s2 = moon.s2, g.s3 = moon.s3, g.s4 = moon.s4, g.s5 = moon.s5;
    g.ss1 = sun.s1, g.ss2 = sun.s2, g.ss3 = sun.s3, g.ss4 = sun.s4, g.ss5 = sun.s5;
    g.sz1 = sun.z1, g.sz3 = sun.z3, g.sz11 = sun.z11, g.sz13 = sun.z13;
    g.sz21 = sun.z21, g.sz23 = sun.z23, g.sz31 = sun.z31, g.sz33 = sun.z33;
    g.z1 = moon.z1, g.z3 = moon.z3, g.z11 = moon.z11, g.z13 = moon.z13;
    g.z21 = moon.z21, g.z23 = moon.z23, g.z31 = moon.z31, g.z33 = moon.z33;
    return g;
}

void deep_space_init(sgp4_model& m, const lunisolar_geometry& g) {
    sgp4_deep_space& ds = m.ds;
    const sgp4_elements& el = m.el;
    // Geopotential resonance coefficients (STR#3 section 10: Q22, Q31, Q33,
    // and the ROOTs: the J_lm-derived amplitudes of the tesseral harmonics).
    constexpr double q22 = 1.7891679e-6, q31 = 2.1460748e-6, q33 = 2.2123015e-7;
    constexpr double root22 = 1.7891679e-6, root44 = 7.3636953e-9, root54 = 2.1765803e-9;
    constexpr double root32 = 3.7393792e-7, root52 = 1.1428639e-7;
    const double nm = m.no_unkozai;
    const double em = el.ecco;
    const double sinim = g.sinim, cosim = g.cosim, emsq = g.emsq;

    // Resonance: 24 h (period 1200..1800 min) and 12 h with e >= 0.5
    // (mean motion 8.26e-3..9.24e-3 rad/min), Rev06 dsinit.
    ds.irez = 0;
    if (nm < 0.0052359877 && nm > 0.0034906585) ds.irez = 1;
    if (nm >= 8.26e-3 && nm <= 9.24e-3 && em >= 0.5) ds.irez = 2;

    // Solar secular terms.
    const double ses = g.ss1 * zns * g.ss5;
    const double sis = g.ss2 * zns * (g.sz11 + g.sz13);
    const double sls = -zns * g.ss3 * (g.sz1 + g.sz3 - 14.0 - 6.0 * emsq);
    const double sghs = g.ss4 * zns * (g.sz31 + g.sz33 - 6.0);
    double shs = -zns * g.ss2 * (g.sz21 + g.sz23);
    // Rev06: no node rate from the Sun or Moon within 3 degrees of 0 or 180
    // (the 1/sin(i) would blow up).
    const bool near_equatorial = el.inclo < 5.2359877e-2 || el.inclo > pi - 5.2359877e-2;
    if (near_equatorial) shs = 0.0;
    if (sinim != 0.0) shs = shs / sinim;
    const double sgs = sghs - cosim * shs;

    // Lunar secular terms.
    ds.dedt = ses + g.s1 * znl * g.s5;
    ds.didt = sis + g.s2 * znl * (g.z11 + g.z13);
    ds.dmdt = sls - znl * g.s3 * (g.z1 + g.z3 - 14.0 - 6.0 * emsq);
    const double sghl = g.s4 * znl * (g.z31 + g.z33 - 6.0);
    double shll = -znl * g.s2 * (g.z21 + g.z23);
    if (near_equatorial) shll = 0.0;
    ds.domdt = sgs + sghl;
    ds.dnodt = shs;
    if (sinim != 0.0) {
        ds.domdt = ds.domdt - cosim / sinim * shll;
        ds.dnodt = ds.dnodt + shll / sinim;
    }

    const double theta = std::fmod(ds.gsto, two_pi);  // tc = 0 at initialisation
    if (ds.irez == 0) return;
    const double aonv = std::pow(nm / wgs72::xke, wgs72::x2o3);

    if (ds.irez == 2) {
        // 12 h resonance: the G functions of e, polynomial fits in STR#3
        // section 10 (two ranges of e; Rev06 keeps STR#3's breakpoints).
        const double cosisq = cosim * cosim;
        const double e = el.ecco;
        const double esq = e * e;
        const double eoc = e * esq;
        const double g201 = -0.306 - (e - 0.64) * 0.440;
        double g211, g310, g322, g410, g422, g520, g533, g521, g532;
        if (e <= 0.65) {
            g211 = 3.616 - 13.2470 * e + 16.2900 * esq;
            g310 = -19.302 + 117.3900 * e - 228.4190 * esq + 156.5910 * eoc;
            g322 = -18.9068 + 109.7927 * e - 214.6334 * esq + 146.5816 * eoc;
            g410 = -41.122 + 242.6940 * e - 471.0940 * esq + 313.9530 * eoc;
            g422 = -146.407 + 841.8800 * e - 1629.014 * esq + 1083.4350 * eoc;
            g520 = -532.114 + 3017.977 * e - 5740.032 * esq + 3708.2760 * eoc;
        } else {
            g211 = -72.099 + 331.819 * e - 508.738 * esq + 266.724 * eoc;
            g310 = -346.844 + 1582.851 * e - 2415.925 * esq + 1246.113 * eoc;
            g322 = -342.585 + 1554.908 * e - 2366.899 * esq + 1215.972 * eoc;
            g410 = -1052.797 + 4758.686 * e - 7193.992 * esq + 3651.957 * eoc;
            g422 = -3581.690 + 16178.110 * e - 24462.770 * esq + 12422.520 * eoc;
            if (e > 0.715) {
                g520 = -5149.66 + 29936.92 * e - 54087.36 * esq + 31324.56 * eoc;
            } else {
                g520 = 1464.74 - 4664.75 * e + 3763.64 * esq;
            }
        }
        if (e < 0.7) {
            g533 = -919.22770 + 4988.6100 * e - 9064.7700 * esq + 5542.21 * eoc;
            g521 = -822.71072 + 4568.6173 * e - 8491.4146 * esq + 5337.524 * eoc;
            g532 = -853.66600 + 4690.2500 * e - 8624.7700 * esq + 5341.4 * eoc;
        } else {
            g533 = -37995.780 + 161616.52 * e - 229838.20 * esq + 109377.94 * eoc;
            g521 = -51752.104 + 218913.95 * e - 309468.16 * esq + 146349.42 * eoc;
            g532 = -40023.880 + 170470.89 * e - 242699.48 * esq + 115605.82 * eoc;
        }
        // The F functions of inclination.
        const double sini2 = sinim * sinim;
        const double f220 = 0.75 * (1.0 + 2.0 * cosim + cosisq);
        const double f221 = 1.5 * sini2;
        const double f321 = 1.875 * sinim * (1.0 - 2.0 * cosim - 3.0 * cosisq);
        const double f322 = -1.875 * sinim * (1.0 + 2.0 * cosim - 3.0 * cosisq);
        const double f441 = 35.0 * sini2 * f220;
        const double f442 = 39.3750 * sini2 * sini2;
        const double f522 = 9.84375 * sinim *
                            (sini2 * (1.0 - 2.0 * cosim - 5.0 * cosisq) + 0.33333333 * (-2.0 + 4.0 * cosim + 6.0 * cosisq));
        const double f523 =
            sinim * (4.92187512 * sini2 * (-2.0 - 4.0 * cosim + 10.0 * cosisq) + 6.56250012 * (1.0 + 2.0 * cosim - 3.0 * cosisq));
        const double f542 = 29.53125 * sinim * (2.0 - 8.0 * cosim + cosisq * (-12.0 + 8.0 * cosim + 10.0 * cosisq));
        const double f543 = 29.53125 * sinim * (-2.0 - 8.0 * cosim + cosisq * (12.0 + 8.0 * cosim - 10.0 * cosisq));

        const double xno2 = nm * nm;
        const double ainv2 = aonv * aonv;
        double temp1 = 3.0 * xno2 * ainv2;
        double temp = temp1 * root22;
        ds.d2201 = temp * f220 * g201;
        ds.d2211 = temp * f221 * g211;
        temp1 = temp1 * aonv;
        temp = temp1 * root32;
        ds.d3210 = temp * f321 * g310;
        ds.d3222 = temp * f322 * g322;
        temp1 = temp1 * aonv;
        temp = 2.0 * temp1 * root44;
        ds.d4410 = temp * f441 * g410;
        ds.d4422 = temp * f442 * g422;
        temp1 = temp1 * aonv;
        temp = temp1 * root52;
        ds.d5220 = temp * f522 * g520;
        ds.d5232 = temp * f523 * g532;
        temp = 2.0 * temp1 * root54;
        ds.d5421 = temp * f542 * g521;
        ds.d5433 = temp * f543 * g533;
        ds.xlamo = std::fmod(el.mo + el.nodeo + el.nodeo - theta - theta, two_pi);
        ds.xfact = m.mdot + ds.dmdt + 2.0 * (m.nodedot + ds.dnodt - rptim) - m.no_unkozai;
    } else {
        // 24 h (synchronous) resonance.
        const double g200 = 1.0 + emsq * (-2.5 + 0.8125 * emsq);
        const double g310 = 1.0 + 2.0 * emsq;
        const double g300 = 1.0 + emsq * (-6.0 + 6.60937 * emsq);
        const double f220 = 0.75 * (1.0 + cosim) * (1.0 + cosim);
        const double f311 = 0.9375 * sinim * sinim * (1.0 + 3.0 * cosim) - 0.75 * (1.0 + cosim);
        double f330 = 1.0 + cosim;
        f330 = 1.875 * f330 * f330 * f330;
        ds.del1 = 3.0 * nm * nm * aonv * aonv;
        ds.del2 = 2.0 * ds.del1 * f220 * g200 * q22;
        ds.del3 = 3.0 * ds.del1 * f330 * g300 * q33 * aonv;
        ds.del1 = ds.del1 * f311 * g310 * q31 * aonv;
        ds.xlamo = std::fmod(el.mo + el.nodeo + el.argpo - theta, two_pi);
        const double xpidot = m.argpdot + m.nodedot;
        ds.xfact = m.mdot + xpidot - rptim + ds.dmdt + ds.domdt + ds.dnodt - m.no_unkozai;
    }
}

void deep_space_secular(const sgp4_model& m, double t, double& em, double& argpm, double& inclm, double& mm,
                        double& nodem, double& nm) {
    const sgp4_deep_space& ds = m.ds;
    // Phases of the resonance terms (STR#3 section 10: FASX2.., G22..).
    constexpr double fasx2 = 0.13130908, fasx4 = 2.8843198, fasx6 = 0.37448087;
    constexpr double g22 = 5.7686396, g32 = 0.95240898, g44 = 1.8014998, g52 = 1.0508330, g54 = 4.4108898;
    constexpr double stepp = 720.0, stepn = -720.0, step2 = 259200.0;  // step2 = 720^2 / 2

    const double theta = std::fmod(ds.gsto + t * rptim, two_pi);
    em += ds.dedt * t;
    inclm += ds.didt * t;
    argpm += ds.domdt * t;
    nodem += ds.dnodt * t;
    mm += ds.dmdt * t;
    if (ds.irez == 0) return;

    // Resonance: Euler-Maclaurin integration of the mean motion and the
    // resonance angle in 720-minute steps from the epoch (STR#3 section 10;
    // Rev06 integrates from the epoch whenever t changes sign or shrinks,
    // which is what starting afresh every call does).
    const double no = m.no_unkozai;
    double atime = 0.0, xni = no, xli = ds.xlamo;
    const double delt = t > 0.0 ? stepp : stepn;
    double xndt = 0.0, xldot = 0.0, xnddt = 0.0, ft = 0.0;
    for (;;) {
        if (ds.irez != 2) {
            xndt = ds.del1 * std::sin(xli - fasx2) + ds.del2 * std::sin(2.0 * (xli - fasx4)) +
                   ds.del3 * std::sin(3.0 * (xli - fasx6));
            xldot = xni + ds.xfact;
            xnddt = ds.del1 * std::cos(xli - fasx2) + 2.0 * ds.del2 * std::cos(2.0 * (xli - fasx4)) +
                    3.0 * ds.del3 * std::cos(3.0 * (xli - fasx6));
            xnddt = xnddt * xldot;
        } else {
            const double xomi = m.el.argpo + m.argpdot * atime;
            const double x2omi = xomi + xomi;
            const double x2li = xli + xli;
            xndt = ds.d2201 * std::sin(x2omi + xli - g22) + ds.d2211 * std::sin(xli - g22) +
                   ds.d3210 * std::sin(xomi + xli - g32) + ds.d3222 * std::sin(-xomi + xli - g32) +
                   ds.d4410 * std::sin(x2omi + x2li - g44) + ds.d4422 * std::sin(x2li - g44) +
                   ds.d5220 * std::sin(xomi + xli - g52) + ds.d5232 * std::sin(-xomi + xli - g52) +
                   ds.d5421 * std::sin(xomi + x2li - g54) + ds.d5433 * std::sin(-xomi + x2li - g54);
            xldot = xni + ds.xfact;
            xnddt = ds.d2201 * std::cos(x2omi + xli - g22) + ds.d2211 * std::cos(xli - g22) +
                    ds.d3210 * std::cos(xomi + xli - g32) + ds.d3222 * std::cos(-xomi + xli - g32) +
                    ds.d5220 * std::cos(xomi + xli - g52) + ds.d5232 * std::cos(-xomi + xli - g52) +
                    2.0 * (ds.d4410 * std::cos(x2omi + x2li - g44) + ds.d4422 * std::cos(x2li - g44) +
                           ds.d5421 * std::cos(xomi + x2li - g54) + ds.d5433 * std::cos(-xomi + x2li - g54));
            xnddt = xnddt * xldot;
        }
        if (std::fabs(t - atime) < stepp) {
            ft = t - atime;
            break;
        }
        xli = xli + xldot * delt + xndt * step2;
        xni = xni + xndt * delt + xnddt * step2;
        atime = atime + delt;
    }
    nm = xni + xndt * ft + xnddt * ft * ft * 0.5;
    const double xl = xli + xldot * ft + xndt * ft * ft * 0.5;
    if (ds.irez != 1) {
        mm = xl - 2.0 * nodem + 2.0 * theta;
    } else {
        mm = xl - nodem - argpm + theta;
    }
    // nm = no + dndt with dndt = nm - no: kept in that form, as Rev06 does.
    const double dndt = nm - no;
    nm = no + dndt;
}

void deep_space_periodics(const sgp4_deep_space& ds, double t, double& ep, double& inclp, double& nodep,
                          double& argpp, double& mp) {
    // Solar terms, then lunar, at the bodies' mean anomalies at t.
    const periodic_sums sun = periodics_at(ds.sun, zns, zes, t);
    const periodic_sums moon = periodics_at(ds.moon, znl, zel, t);
    // Rev06 keeps the epoch offsets (peo, pinco, ...) at zero: the periodics
    // are applied in full, not relative to the epoch.
    const double pe = sun.e + moon.e;
    const double pinc = sun.i + moon.i;
    const double pl = sun.l + moon.l;
    double pgh = sun.gh + moon.gh;
    double ph = sun.h + moon.h;

    inclp = inclp + pinc;
    ep = ep + pe;
    const double sinip = std::sin(inclp);
    const double cosip = std::cos(inclp);
    if (inclp >= 0.2) {
        ph = ph / sinip;
        pgh = pgh - cosip * ph;
        argpp = argpp + pgh;
        nodep = nodep + ph;
        mp = mp + pl;
    } else {
        // Lyddane's form for small inclinations (STR#3 section 10, with
        // Rev06's fix keeping the node on the branch of its previous value).
        const double sinop = std::sin(nodep);
        const double cosop = std::cos(nodep);
        double alfdp = sinip * sinop;
        double betdp = sinip * cosop;
        const double dalf = ph * cosop + pinc * cosip * sinop;
        const double dbet = -ph * sinop + pinc * cosip * cosop;
        alfdp = alfdp + dalf;
        betdp = betdp + dbet;
        nodep = std::fmod(nodep, two_pi);
        // ('a' mode would wrap a negative node to [0, 2 pi) here; 'i' does not.)
        double xls = mp + argpp + cosip * nodep;
        const double dls = pl + pgh - pinc * nodep * sinip;
        xls = xls + dls;
        const double xnoh = nodep;
        nodep = std::atan2(alfdp, betdp);
        if (std::fabs(xnoh - nodep) > pi) {
            if (nodep < xnoh) {
                nodep = nodep + two_pi;
            } else {
                nodep = nodep - two_pi;
            }
        }
        mp = mp + pl;
        argpp = xls - mp - cosip * nodep;
    }
}

}  // namespace swarmprop::detail
