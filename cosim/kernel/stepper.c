/*
 * The compiled step loop of the cosim master (cosim.kernel).
 *
 * Between two guidance updates the master does the same few things every step: read
 * the plant's outputs, check them, run the tracker on the held direction, write the two
 * commands, call doStep, and copy the step into the rows of the log's trace. This file
 * does exactly that for a run of steps, calling the FMU's own FMI 2.0 or 3.0 functions
 * through the pointers fmpy resolved, so Python is entered once per run of steps instead
 * of a dozen times per step.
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
       GET_FAILED = 6, STOPPED = 7 };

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

static int get_outputs(const Fmu *c, double *y) {
    if (c->fmi_version == 2)
        return ((fmi2_get_real)c->get_real)(c->component, c->out_vr, (size_t)c->n_out, y);
    return ((fmi3_get_f64)c->get_real)(c->component, c->out_vr, (size_t)c->n_out, y,
                                       (size_t)c->n_out);
}

/* Finite and within the output bound (cosim.slaves.base.OUTPUT_BOUND): what the master's
 * and the slave's per-step checks accept. */
static bool outputs_ok(const Fmu *c, const double *y) {
    for (int64_t i = 0; i < c->n_out; i++) {
        if (!(fabs(y[i]) <= c->output_bound)) return false; /* NaN fails too */
    }
    return true;
}

/*
 * Steps run->k_from .. run->k_to - 1 with the held reference (psi_ref, gamma_ref), rad.
 *
 * On entry `rows->y` holds the outputs at k_from (read and checked); each step then
 * commands, steps, and reads and checks the outputs at k + 1 into `y`, so on a DONE
 * return `y` holds the checked outputs at k_to and `stop->read_ns` the time their read
 * took. For each step k, row k - k_row0 of the trace gets t, the own state, the target
 * states, the known flags (`known_now`, one byte a target), the commands and the phase
 * times; the first row's read, datalink, guidance and observers times are the caller's
 * (`first_ns`). `vertical`: the held direction has no horizontal part (the tracker then
 * keeps its previous heading reference, or the current heading before its first
 * command). `hold`: command (hold_phi, hold_theta) instead, the tracker left alone (an
 * escape manoeuvre of the plant-verified look-ahead).
 */
EXPORT int cosim_steps(const Fmu *c, const Timing *tm, const TrackerConfig *tc, TrackerState *s,
                       Watch *w, const Rows *rows, const Run *run, Stop *stop) {
    const int64_t n_own = 10, n_t = c->n_targets, n_tg = 6 * n_t;
    const int64_t k_from = run->k_from, k_to = run->k_to, k_row0 = run->k_row0;
    const double psi_ref = run->psi_ref, gamma_ref = run->gamma_ref;
    const int64_t *first = run->first_ns;
    double *y = rows->y;
    bool fmi3 = c->fmi_version == 3;
    bool ev = false, term = false, early = false;
    double last = 0.0;
    int64_t read_ns = first[0];
    for (int64_t k = k_from; k < k_to; k++) {
        const int64_t row = k - k_row0;
        int64_t *timing = rows->timing_ns + row * N_PHASES;
        int64_t c1 = now_ns();
        const double t = tm->t0 + (double)k * tm->h;
        rows->t[row] = t;
        double *own = rows->own + row * n_own;
        for (int64_t i = 0; i < n_own; i++) own[i] = y[i];
        double *tg = rows->targets + row * n_tg;
        for (int64_t i = 0; i < n_tg; i++) tg[i] = y[n_own + i];
        uint8_t *kn = rows->known + row * n_t;
        for (int64_t i = 0; i < n_t; i++) kn[i] = rows->known_now[i];

        double u[2];
        if (run->hold) { /* an escape manoeuvre's held commands (cosim.lookahead.verify.Pilot) */
            u[0] = run->hold_phi;
            u[1] = run->hold_theta;
        } else {
            double pr = psi_ref;
            if (run->vertical) pr = s->started ? s->psi_last : y[6];
            cosim_tracker_command(tc, s, pr, gamma_ref, y[6], y[7], y[8], y[9], &u[0], &u[1]);
        }
        rows->cmd[2 * row] = u[0];
        rows->cmd[2 * row + 1] = u[1];
        stop->phi_com = u[0];
        stop->theta_com = u[1];
        int64_t c2 = now_ns();

        int st;
        if (fmi3)
            st = ((fmi3_set_f64)c->set_real)(c->component, c->in_vr, 2, u, 2);
        else
            st = ((fmi2_set_real)c->set_real)(c->component, c->in_vr, 2, u);
        if (st > 1) {
            stop->k = k;
            stop->status = st;
            return SET_FAILED;
        }
        if (w != NULL) {
            struct timespec ts;
            clock_gettime(CLOCK_MONOTONIC, &ts);
            w->since = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
            w->t = t;
            atomic_store(&w->seq, 2 * k + 1);
        }
        if (fmi3)
            st = ((fmi3_do_step)c->do_step)(c->component, t, tm->h, true, &ev, &term, &early,
                                            &last);
        else
            st = ((fmi2_do_step)c->do_step)(c->component, t, tm->h, 1);
        if (w != NULL) {
            int64_t odd = 2 * k + 1;
            if (!atomic_compare_exchange_strong(&w->seq, &odd, 2 * k + 2)) {
                stop->k = k;
                return TAKEN_OVER; /* the thread is finalising the run: touch nothing */
            }
            struct timespec ts;
            clock_gettime(CLOCK_MONOTONIC, &ts);
            double took = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec - w->since;
            if (took > c->timeout_s) {
                stop->k = k;
                stop->took_s = took;
                return TIMED_OUT; /* the step is not complete: its row is not counted */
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
        if (st > 1) {
            stop->k = k;
            stop->status = st;
            return STEP_FAILED;
        }
        /* the outputs at k + 1 (the next row's, or the caller's at k_to) */
        st = get_outputs(c, y);
        read_ns = now_ns() - c3;
        if (st > 1) {
            stop->k = k + 1;
            stop->status = st;
            return GET_FAILED;
        }
        if (!outputs_ok(c, y)) {
            stop->k = k + 1;
            return BAD_OUTPUTS;
        }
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
