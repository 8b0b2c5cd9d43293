/*
 * The compiled step loop of the cosim master (cosim.kernel).
 *
 * Between two guidance updates the master does the same few things every step: read
 * the plant's outputs, check them, run the tracker on the held direction, write the two
 * commands, call doStep, and copy the step into the rows of the log's trace. This file
 * does exactly that for a run of steps, calling the FMUs' own FMI 2.0 or 3.0 functions
 * through the pointers fmpy resolved, so Python is entered once per run of steps instead
 * of a dozen times per step. The plant is one FMU with the built-in names or several
 * (a port-mapped plant, target FMUs): their outputs become the master's roles with a
 * gather, a scale and an offset, as cosim.slaves.system does it, operation for operation.
 *
 * The tracker is guidance.tracker.Tracker.command_angles, line for line: the same
 * operations in the same order on IEEE doubles, the same libm functions CPython's math
 * module calls (tan, atan, fmod), built with -ffp-contract=off. The Python tracker is
 * the oracle; tests/cosim/kernel/test_kernel.py checks the two agree bit for bit.
 *
 * Nothing here allocates, prints or keeps state between calls: the tracker's state
 * lives in a struct the caller owns (cosim.kernel.binding keeps it in step with the
 * Python Tracker), the rows in the caller's numpy arrays.
 */
#define _POSIX_C_SOURCE 200809L /* clock_gettime under -std=c11 */
#include <math.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <time.h>

#include "cosim_structs.h" /* generated from cosim.kernel.structs (and guidance.tracker) */

#define EXPORT __attribute__((visibility("default")))

#define PI 3.14159265358979323846 /* the double math.pi is */

/* FMI 2.0 and 3.0 signatures (the standard's), so no header is needed. */
typedef int (*fmi2_get_real)(void *, const unsigned int *, size_t, double *);
typedef int (*fmi2_set_real)(void *, const unsigned int *, size_t, const double *);
typedef int (*fmi2_do_step)(void *, double, double, int);
typedef int (*fmi3_get_f64)(void *, const unsigned int *, size_t, double *, size_t);
typedef int (*fmi3_set_f64)(void *, const unsigned int *, size_t, const double *, size_t);
typedef int (*fmi3_do_step)(void *, double, double, bool, bool *, bool *, bool *, double *);

/* Where a run of steps stopped, and why (cosim.kernel.binding reads it). */
enum { DONE = 0, BAD_OUTPUTS = 1, SET_FAILED = 2, STEP_FAILED = 3, TIMED_OUT = 4, TAKEN_OVER = 5,
       GET_FAILED = 6, STOPPED = 7, GUIDE = 8 };

/* resolve.c */
void cosim_conflict_fields(const double *r, const double *v, const double *m, double look,
                           double rounding, double *C_out, int *hit, double *t1_out,
                           double *t2_out);

int64_t cosim_one_target(double *in, const double *circle, double *work, int64_t work_len,
                         double look, const double *cur, const double *r, const double *vt,
                         const double *sm, double *u);

int64_t cosim_guard_resolve(double *in, const double *circle, double *work, int64_t work_len,
                            int N, double look, const double *cur, const double *y,
                            const double *yt, const int64_t *slots, int dead_reckon,
                            const double *sm, double *out);

/* BAND_SLACK: how far inside the flight-path envelope an avoiding direction must be for
 * guidance.envelope to keep it whatever math.hypot's last bit (its test uses hypot, this
 * one sqrt(x^2 + y^2), which can differ by an ulp); nearer the edge Python decides. */
#define BAND_SLACK 1e-14

/*
 * An avoiding direction u that guidance.envelope.constrain_flight_path keeps (inside
 * the flight-path envelope by more than BAND_SLACK): 1 and its reference angles as
 * guidance.tracker.reference_angles computes them; else 0 (Python decides).
 */
static int in_envelope(const Guard *g, const double *u, double *psi, double *gamma) {
    const double h2 = u[0] * u[0] + u[1] * u[1];
    if (!(1e-280 < h2 && h2 < 1e280)) return 0; /* vertical */
    const double gam = atan2(u[2], sqrt(h2));
    if (g->g_max < 0.5 * PI && !(fabs(gam) <= g->g_max + 1e-12 - BAND_SLACK)) return 0;
    *psi = atan2(u[1], u[0]);
    *gamma = gam;
    return 1;
}

/*
 * The guard at guidance step k (cosim.kernel.loop.CompiledSteps.arm_guard): guidance's
 * answer on the roles read at k, decided as guidance.resolution.resolve decides it on
 * its fast paths, operation for operation, when the own UAV's current direction is a
 * unit vector guidance.single can take. "Targets" are the n_known guidance knows (the
 * plant's slots `known`, in order):
 * - without `avoid`: the clear nominal (its reference angles psi_n, gamma_n) when the
 *   nominal direction's line meets no target's margined region within the look-ahead
 *   and starts outside every one (guidance.single.resolve_one's test);
 * - with `avoid` and one target: that, or where the line meets the region (the own UAV
 *   outside it) one_target's answer (cosim_one_target);
 * - with `avoid` and more targets: the compiled resolution (cosim_guard_resolve);
 * an avoiding answer kept when guidance.envelope keeps it (in_envelope). Then the
 * step's record is written (k, kind 0 clear or 1 avoiding, u[3], then for each target
 * its entry time, the conflicts by entry time (-1 after the last), considered and
 * active: cosim_resolve_exact's out), *psi, *gamma and *vertical set to the new
 * reference and 1 returned; else 0, and Python decides at k.
 */
static int guard_step(Guard *g, int64_t k, const double *y, const double *yt, double *psi,
                      double *gamma, bool *vertical) {
    const int64_t n_t = g->n_known; /* the targets guidance knows: slots g->known[j] */
    if (g->count >= g->cap) return 0;
    const double c0 = y[3] / g->V, c1 = y[4] / g->V, c2 = y[5] / g->V; /* v_own / speed */
    const double n2 = c0 * c0 + c1 * c1 + c2 * c2;                    /* guidance._checks.norm2 */
    if (!(1e-280 < n2 && n2 < 1e280)) return 0;
    double *rec = g->rec + g->count * (5 + 4 * n_t);
    const double d = sqrt(n2); /* guidance.single._unit */
    const double cur[3] = {c0 / d, c1 / d, c2 / d};
    int avoiding = 0;
    if (n_t > 1 && g->avoid) {
        int64_t code = cosim_guard_resolve(g->exact_in, g->circle, g->work, g->work_n, (int)n_t,
                                           g->look, cur, y, yt, g->known, (int)g->dead_reckon,
                                           g->s, rec + 2);
        if (code < 0) g->work_need = -code; /* the next arm brings more workspace */
        if (code != 1 && code != 2) return 0;
        avoiding = code == 2;
    } else {
        double r_hit[3], vt_hit[3];
        for (int64_t j = 0; j < n_t; j++) {
            const double *tg = yt + 6 * g->known[j];
            double r[3], v[3], C, t1, t2;
            int hit;
            for (int i = 0; i < 3; i++) {
                const double pos = g->dead_reckon ? tg[i] + tg[3 + i] * 0.0 : tg[i];
                r[i] = y[i] - pos;
                v[i] = g->V * g->n[i] - tg[3 + i];
            }
            cosim_conflict_fields(r, v, g->m + 3 * j, g->look, g->rounding, &C, &hit, &t1, &t2);
            if (C < 0.0) return 0;
            if (hit) {
                if (!g->avoid) return 0; /* (avoid: n_t is 1) */
                avoiding = 1;
                for (int i = 0; i < 3; i++) r_hit[i] = r[i], vt_hit[i] = tg[3 + i];
            }
            rec[5 + j] = t2 > 0.0 ? t1 : NAN;
        }
        for (int64_t j = 0; j < n_t; j++) { /* as cosim_resolve_exact's out */
            rec[5 + n_t + j] = avoiding ? (double)j : -1.0;
            rec[5 + 2 * n_t + j] = rec[5 + 3 * n_t + j] = avoiding ? 1.0 : 0.0;
        }
        if (avoiding) {
            int64_t code = cosim_one_target(g->exact_in, g->circle, g->work, g->work_n, g->look,
                                            cur, r_hit, vt_hit, g->s, rec + 2);
            if (code < 0) g->work_need = -code; /* the next arm brings more workspace */
            if (code != 1) return 0;
        }
    }
    if (avoiding) {
        if (!in_envelope(g, rec + 2, psi, gamma)) return 0;
        *vertical = false;
    } else {
        for (int i = 0; i < 3; i++) rec[2 + i] = g->n[i];
        *psi = g->psi_n;
        *gamma = g->gamma_n;
        *vertical = g->vertical_n != 0;
    }
    rec[1] = avoiding ? 1.0 : 0.0;
    rec[0] = (double)k;
    g->count++;
    return 1;
}

/* sizeof each struct, in the order of COSIM_STRUCTS: the binding checks its ctypes view. */
EXPORT void cosim_struct_sizes(int64_t *out) {
    int64_t i = 0;
#define X(name) out[i++] = (int64_t)sizeof(name);
    COSIM_STRUCTS
#undef X
}

static int64_t now_ns(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

static double wrap_angle(double angle) {
    const double two_pi = 2.0 * PI;
    double wrapped = fmod(angle + PI, two_pi);
    if (wrapped <= 0.0) wrapped += two_pi;
    return wrapped - PI;
}

static double clampd(double x, double lo, double hi) { /* Python's max(lo, min(hi, x)) */
    const double m = (x < hi) ? x : hi; /* min(hi, x): x only if x < hi */
    return (m > lo) ? m : lo;           /* max(lo, m): m only if m > lo */
}

/* guidance.tracker.Tracker.command_angles without explicit rates. */
EXPORT void cosim_tracker_command(const TrackerConfig *c, TrackerState *s, double psi_ref,
                                  double gamma_ref, double psi, double theta, double phi,
                                  double V_H, double *phi_com, double *theta_com) {
    if (V_H < c->min_speed) V_H = c->min_speed;
    const double pitch_lim = c->pitch_lim;
    if (gamma_ref > pitch_lim)
        gamma_ref = pitch_lim;
    else if (gamma_ref < -pitch_lim)
        gamma_ref = -pitch_lim;

    double psi_ref_rate, gamma_ref_rate;
    const double r_max = c->g * c->tan_bank_lim / V_H;
    const double g_max = c->g / V_H;
    if (!s->started) {
        s->started = 1;
        s->psi_last = psi_ref;
        s->gamma_last = gamma_ref;
    } else if (psi_ref != s->psi_last || gamma_ref != s->gamma_last) {
        int64_t n = s->n_since + 1;
        double d_psi = wrap_angle(psi_ref - s->psi_last);
        double d_gam = gamma_ref - s->gamma_last;
        double raw_psi = 0.0, raw_gam = 0.0;
        if (n <= c->window_steps) {
            if (d_psi * s->psi_d > 0.0) raw_psi = d_psi / ((double)n * c->h);
            if (d_gam * s->gamma_d > 0.0) raw_gam = d_gam / ((double)n * c->h);
            if (fabs(raw_psi) > r_max) raw_psi = 0.0;
            if (fabs(raw_gam) > g_max) raw_gam = 0.0;
        } else {
            d_psi = d_gam = 0.0;
        }
        s->psi_d = d_psi;
        s->gamma_d = d_gam;
        s->psi_raw = raw_psi;
        s->gamma_raw = raw_gam;
        s->psi_last = psi_ref;
        s->gamma_last = gamma_ref;
        s->n_since = 0;
    } else {
        s->n_since += 1;
        if (s->n_since > c->window_steps) {
            s->psi_raw = s->gamma_raw = 0.0;
            s->psi_d = s->gamma_d = 0.0;
        }
    }
    if (s->shape) {
        const double held = (double)s->n_since * c->h;
        const double h = c->h;
        s->psi_w += (s->psi_raw - s->psi_w) * (h * c->wn_psi);
        s->gamma_w += (s->gamma_raw - s->gamma_w) * (h * c->wn_gamma);
        const double w_psi = clampd(s->psi_w, -r_max, r_max);
        const double w_gam = clampd(s->gamma_w, -g_max, g_max);
        if (s->psi_raw != 0.0) psi_ref = s->psi_last + w_psi * held;
        if (s->gamma_raw != 0.0)
            gamma_ref = clampd(s->gamma_last + w_gam * held, -pitch_lim, pitch_lim);
        psi_ref_rate = w_psi;
        gamma_ref_rate = w_gam;
    } else {
        psi_ref_rate = 0.0;
        gamma_ref_rate = 0.0;
    }

    /* Heading loop, in w = tan(phi) units. */
    const double tan_lim = c->tan_bank_lim;
    double w_ff = psi_ref_rate * V_H / c->g;
    if (w_ff > tan_lim)
        w_ff = tan_lim;
    else if (w_ff < -tan_lim)
        w_ff = -tan_lim;
    const double e_psi = wrap_angle(psi - psi_ref);
    const double k_psi = c->k_psi * V_H;
    double u = w_ff - k_psi * e_psi - c->k_bank * (tan(phi) - w_ff);
    const double k_int = c->k_psi_int * V_H;
    if (k_int != 0.0) u -= k_int * s->psi_int;
    for (int64_t j = 0; j < c->d; j++) u -= c->k_bank_d[j] * (s->p[j] - w_ff);
    double u_sat = u;
    if (u > tan_lim)
        u_sat = tan_lim;
    else if (u < -tan_lim)
        u_sat = -tan_lim;
    if (k_int != 0.0) {
        const double dz = c->h * e_psi;
        if (u_sat == u || (u > u_sat) == (k_int * dz > 0.0)) s->psi_int += dz;
    }
    *phi_com = atan(u_sat);

    /* Flight-path loop. */
    const double g_ff = gamma_ref + c->tau_theta * gamma_ref_rate;
    const double e_gam = theta - gamma_ref;
    double v = g_ff - c->k_gamma * e_gam;
    const double k_gi = c->k_gamma_int;
    if (k_gi != 0.0) v -= k_gi * s->g_int;
    for (int64_t j = 0; j < c->d; j++) v -= c->k_pitch_d[j] * (s->q[j] - g_ff);
    double v_sat = v;
    if (v > pitch_lim)
        v_sat = pitch_lim;
    else if (v < -pitch_lim)
        v_sat = -pitch_lim;
    if (k_gi != 0.0) {
        const double dz = c->h * e_gam;
        if (v_sat == v || (v > v_sat) == (k_gi * dz > 0.0)) s->g_int += dz;
    }
    if (c->d > 0) {
        for (int64_t j = c->d - 1; j > 0; j--) {
            s->p[j] = s->p[j - 1];
            s->q[j] = s->q[j - 1];
        }
        s->p[0] = u_sat;
        s->q[0] = v_sat;
    }
    *theta_com = v_sat;
}

static int get_outputs(const Fmu *f) {
    if (f->fmi_version == 2)
        return ((fmi2_get_real)f->get_real)(f->component, f->out_vr, (size_t)f->n_out, f->y);
    return ((fmi3_get_f64)f->get_real)(f->component, f->out_vr, (size_t)f->n_out, f->y,
                                       (size_t)f->n_out);
}

/* Finite and within the output bound (cosim.slaves.base.OUTPUT_BOUND): what the master's
 * and the slave's per-step checks accept. */
static bool outputs_ok(const Fmu *f, double bound) {
    for (int64_t i = 0; i < f->n_out; i++) {
        if (!(fabs(f->y[i]) <= bound)) return false; /* NaN fails too */
    }
    return true;
}

/* math.hypot(x, y) of CPython 3.11, bit for bit: the correctly rounded norm. The squares
 * are summed with their rounding errors kept (fma gives each product's error exactly),
 * after a scaling by a power of two that loses nothing; the square root is then corrected
 * by one Newton step computed in the same extended arithmetic. glibc's hypot rounds
 * differently in about one case in 300. Finite arguments only (the outputs are checked). */
typedef struct {
    double hi, lo;
} two_double;

static two_double sum_exact(double a, double b) { /* |a| >= |b| */
    const double x = a + b;
    const two_double r = {x, (a - x) + b};
    return r;
}

static two_double product_exact(double a, double b) {
    const double z = a * b;
    const two_double r = {z, fma(a, b, -z)};
    return r;
}

EXPORT double cosim_hypot(double a, double b) {
    a = fabs(a);
    b = fabs(b);
    if (isinf(a) || isinf(b)) return INFINITY;
    if (isnan(a) || isnan(b)) return NAN;
    double big = a > b ? a : b;
    if (big == 0.0) return big;
    int e;
    frexp(big, &e);
    double lift = 1.0;
    if (e < -1023) { /* subnormal: scale up first (ldexp(1, -e) would overflow) */
        lift = 2.2250738585072014e-308; /* DBL_MIN */
        a /= lift;
        b /= lift;
        big /= lift;
        frexp(big, &e);
    }
    const double scale = ldexp(1.0, -e);
    double csum = 1.0, frac1 = 0.0, frac2 = 0.0;
    const double v[2] = {a * scale, b * scale};
    two_double pr, sm;
    for (int i = 0; i < 2; i++) {
        pr = product_exact(v[i], v[i]);
        sm = sum_exact(csum, pr.hi);
        csum = sm.hi;
        frac1 += pr.lo;
        frac2 += sm.lo;
    }
    double h = sqrt(csum - 1.0 + (frac1 + frac2));
    pr = product_exact(-h, h);
    sm = sum_exact(csum, pr.hi);
    csum = sm.hi;
    frac1 += pr.lo;
    frac2 += sm.lo;
    const double x = csum - 1.0 + (frac1 + frac2);
    h += x / (2.0 * h);
    return lift == 1.0 ? h / scale : lift * (h / scale);
}

/* cosim.slaves.system's heading wrap into (-pi, pi]: math.remainder is exact, so C's
 * remainder gives the same double. */
EXPORT double cosim_wrap_heading(double psi) {
    const double tau = 2.0 * PI;
    const double w = remainder(psi, tau);
    return w <= -PI ? w + tau : w;
}

/* The roles from the FMUs' outputs just read: cosim.slaves.system.SystemPlant.read, the
 * same operations in the same order (a gather, a scale and, for the own state, an offset;
 * then the derived heading, velocity and V_H). */
static void convert(const Plant *p) {
    double *o = p->own;
    for (int64_t i = 0; i < 9; i++) o[i] = *p->own_src[i] * p->own_scale[i] + p->own_offset[i];
    if (p->polar) {
        const double psi = cosim_wrap_heading(o[6]);
        const double gamma = o[3], speed = o[4];
        const double vh = speed * cos(gamma);
        o[3] = vh * cos(psi);
        o[4] = vh * sin(psi);
        o[5] = speed * sin(gamma);
        o[6] = psi;
        o[9] = vh;
    } else {
        const double vx = o[3], vy = o[4];
        o[6] = p->has_heading ? cosim_wrap_heading(o[6]) : atan2(vy, vx);
        o[9] = cosim_hypot(vx, vy);
    }
    const int64_t n_tg = 6 * p->n_targets;
    for (int64_t j = 0; j < n_tg; j++) p->targets[j] = *p->target_src[j] * p->target_scale[j];
}

/*
 * Steps run->k_from .. run->k_to - 1 with the held reference (psi_ref, gamma_ref), rad.
 *
 * On entry `p->own` and `p->targets` hold the roles at k_from (read and checked); each
 * step then commands the first FMU, steps every FMU in order, reads and checks the
 * outputs of each and converts them into the roles at k + 1, so on a DONE return the
 * roles (and each FMU's output buffer) are the checked ones at k_to and `stop->read_ns`
 * the time their read took. For each step k, row k - k_row0 of the trace gets t, the own
 * state, the target states, the known flags (`known_now`, one byte a target), the
 * commands and the phase times; the first row's read, datalink, guidance and observers
 * times are the caller's (`first_ns`). `vertical`: the held direction has no horizontal
 * part (the tracker then keeps its previous heading reference, or the current heading
 * before its first command). `hold`: command (hold_phi, hold_theta) instead, the tracker
 * left alone (an escape manoeuvre of the plant-verified look-ahead). A failed call stops
 * the run with the FMU's index in `stop->fmu`. With the guard `g` on, each guidance
 * step after k_from (and k_from itself with `check_first`) is flown through while
 * guard_step decides guidance's answer there, the reference changed to it; the first it
 * does not decide ends the run with GUIDE, its roles read (as on DONE).
 */
EXPORT int cosim_steps(const Plant *p, const Timing *tm, const TrackerConfig *tc,
                       TrackerState *s, Watch *w, const Rows *rows, const Run *run, Stop *stop,
                       Guard *g) {
    const int64_t n_own = 10, n_t = p->n_targets, n_tg = 6 * n_t, n_fmu = p->n_fmu;
    const int64_t k_from = run->k_from, k_to = run->k_to, k_row0 = run->k_row0;
    double psi_ref = run->psi_ref, gamma_ref = run->gamma_ref; /* the guard may change them */
    bool vertical = run->vertical;
    const int64_t *first = run->first_ns;
    const Fmu *own_fmu = &p->fmus[0];
    const double *y = p->own, *yt = p->targets;
    bool ev = false, term = false, early = false;
    double last = 0.0;
    int64_t read_ns = first[0];
    const bool guarded = g != NULL && g->on;
    for (int64_t k = k_from; k < k_to; k++) {
        if (guarded && k % g->every == 0 && (k > k_from || g->check_first) &&
            !guard_step(g, k, y, yt, &psi_ref, &gamma_ref, &vertical)) {
            stop->k = k; /* the roles at k are read and checked: Python guides there */
            stop->read_ns = read_ns;
            return GUIDE;
        }
        const int64_t row = k - k_row0;
        int64_t *timing = rows->timing_ns + row * N_PHASES;
        int64_t c1 = now_ns();
        const double t = tm->t0 + (double)k * tm->h;
        rows->t[row] = t;
        double *own = rows->own + row * n_own;
        for (int64_t i = 0; i < n_own; i++) own[i] = y[i];
        double *tg = rows->targets + row * n_tg;
        for (int64_t i = 0; i < n_tg; i++) tg[i] = yt[i];
        uint8_t *kn = rows->known + row * n_t;
        for (int64_t i = 0; i < n_t; i++) kn[i] = rows->known_now[i];

        double u[2];
        if (run->hold) { /* an escape manoeuvre's held commands (cosim.lookahead.verify.Pilot) */
            u[0] = run->hold_phi;
            u[1] = run->hold_theta;
        } else {
            double pr = psi_ref;
            if (vertical) pr = s->started ? s->psi_last : y[6];
            cosim_tracker_command(tc, s, pr, gamma_ref, y[6], y[7], y[8], y[9], &u[0], &u[1]);
        }
        rows->cmd[2 * row] = u[0];
        rows->cmd[2 * row + 1] = u[1];
        stop->phi_com = u[0];
        stop->theta_com = u[1];
        int64_t c2 = now_ns();

        /* in the FMU's units and sign convention (1.0 for the built-in names: exact) */
        const double u_fmu[2] = {u[0] * p->cmd_scale[0], u[1] * p->cmd_scale[1]};
        int st;
        if (own_fmu->fmi_version == 3)
            st = ((fmi3_set_f64)own_fmu->set_real)(own_fmu->component, own_fmu->in_vr, 2, u_fmu,
                                                   2);
        else
            st = ((fmi2_set_real)own_fmu->set_real)(own_fmu->component, own_fmu->in_vr, 2, u_fmu);
        if (st > 1) {
            stop->k = k;
            stop->fmu = 0;
            stop->status = st;
            return SET_FAILED;
        }
        for (int64_t m = 0; m < n_fmu; m++) {
            const Fmu *f = &p->fmus[m];
            const int64_t odd = 2 * (k * n_fmu + m) + 1;
            if (w != NULL) {
                struct timespec ts;
                clock_gettime(CLOCK_MONOTONIC, &ts);
                w->since = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
                w->t = t;
                atomic_store(&w->seq, odd);
            }
            if (f->fmi_version == 3)
                st = ((fmi3_do_step)f->do_step)(f->component, t, tm->h, true, &ev, &term, &early,
                                                &last);
            else
                st = ((fmi2_do_step)f->do_step)(f->component, t, tm->h, 1);
            if (w != NULL) {
                int64_t expected = odd;
                if (!atomic_compare_exchange_strong(&w->seq, &expected, odd + 1)) {
                    stop->k = k;
                    stop->fmu = m;
                    return TAKEN_OVER; /* the thread is finalising the run: touch nothing */
                }
                struct timespec ts;
                clock_gettime(CLOCK_MONOTONIC, &ts);
                double took = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec - w->since;
                if (took > p->timeout_s) {
                    stop->k = k;
                    stop->fmu = m;
                    stop->took_s = took;
                    return TIMED_OUT; /* the step is not complete: its row is not counted */
                }
            }
            if (st > 1) { /* the row's times are not needed: the step is not complete */
                stop->k = k;
                stop->fmu = m;
                stop->status = st;
                return STEP_FAILED;
            }
        }
        int64_t c3 = now_ns();
        if (k == k_from) {
            timing[0] = first[0];
            timing[1] = first[1];
            timing[2] = first[2];
            timing[5] = first[3];
        } else {
            timing[0] = read_ns;
            timing[1] = 0;
            timing[2] = 0;
            timing[5] = 0;
        }
        timing[3] = c2 - c1;
        timing[4] = c3 - c2;
        /* the outputs at k + 1 (the next row's, or the caller's at k_to) */
        for (int64_t m = 0; m < n_fmu; m++) {
            const Fmu *f = &p->fmus[m];
            st = get_outputs(f);
            if (st > 1) {
                stop->k = k + 1;
                stop->fmu = m;
                stop->status = st;
                return GET_FAILED;
            }
            if (!outputs_ok(f, p->output_bound)) {
                stop->k = k + 1;
                stop->fmu = m;
                return BAD_OUTPUTS;
            }
        }
        if (p->mapped) convert(p);
        read_ns = now_ns() - c3;
        if (w != NULL && atomic_load(&w->stop) && k + 1 < k_to) {
            stop->k = k + 1; /* a signal: back to Python at this step boundary */
            stop->read_ns = read_ns;
            return STOPPED;
        }
    }
    stop->k = k_to;
    stop->read_ns = read_ns;
    return DONE;
}

/*
 * One FMU flown on its own, no inputs written: n steps of h, step j from t0 + j h, its
 * outputs read before the first step and after each into rows (n + 1, f->n_out). The true
 * track of a manoeuvring target (cosim.traffic) is the built-in plant's, flown so with the
 * own UAV inactive. Returns 0, or the 1-based step whose doStep (or the read after it; 0:
 * the first read) failed with `*status`.
 */
EXPORT int64_t cosim_fly(const Fmu *f, double t0, double h, int64_t n, double *rows,
                         int *status) {
    bool ev = false, term = false, early = false;
    double last = 0.0;
    const int64_t w = f->n_out;
    int st = get_outputs(f);
    for (int64_t i = 0; i < w; i++) rows[i] = f->y[i];
    if (st > 1) {
        *status = st;
        return 0;
    }
    for (int64_t j = 0; j < n; j++) {
        const double t = t0 + (double)j * h;
        if (f->fmi_version == 3)
            st = ((fmi3_do_step)f->do_step)(f->component, t, h, true, &ev, &term, &early, &last);
        else
            st = ((fmi2_do_step)f->do_step)(f->component, t, h, 1);
        if (st <= 1) st = get_outputs(f);
        if (st > 1) {
            *status = st;
            return j + 1;
        }
        double *row = rows + (j + 1) * w;
        for (int64_t i = 0; i < w; i++) row[i] = f->y[i];
    }
    *status = 0;
    return 0;
}

/* The watchdog thread's side (cosim.watchdog): take the run over from the doStep whose
 * `seq` it saw, unless that doStep has returned meanwhile. */
EXPORT int cosim_watch_take_over(Watch *w, int64_t seq) {
    int64_t expected = seq;
    return atomic_compare_exchange_strong(&w->seq, &expected, -1) ? 1 : 0;
}

EXPORT int64_t cosim_watch_seq(Watch *w) { return atomic_load(&w->seq); }

/* The thread saw SIGINT or SIGTERM: the run of steps ends at the next step boundary. */
EXPORT void cosim_watch_request_stop(Watch *w) { atomic_store(&w->stop, 1); }

/* The clock `since` is read on (CLOCK_MONOTONIC, s), for the thread's comparisons. */
EXPORT double cosim_now_s(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
