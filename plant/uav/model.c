/* UAVPlant physics: point mass at constant speed V in a coordinated turn, with
 * first-order lags from the commanded to the achieved bank and flight-path angle.
 * Targets move at constant velocity from their start position (their outputs computed
 * from the time since the start) or, with manoeuvres, fly piecewise-constant turn rate,
 * vertical rate and horizontal acceleration, integrated by the own UAV's RK4.
 * Equations and conventions: readme.md.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model.h"

#define PI 3.14159265358979323846
#define HALF_PI (0.5 * PI)

/* MAX_SUBSTEP_PER_TAU, the start values DEFAULT_* and the other constants and limits
 * come from plant_constants.h, generated from plant/constants.py. */

typedef enum { KindIndependent, KindInput, KindParameter, KindOutput } Kind;

typedef struct {
    unsigned vr;
    const char *name;
    Kind kind;
    bool isBoolean;
} OwnVariable;

static const OwnVariable OWN[] = {
    {vr_time, "time", KindIndependent, false},
    {vr_phi_com, "phi_com", KindInput, false},
    {vr_theta_com, "theta_com", KindInput, false},
    {vr_V, "V", KindParameter, false},
    {vr_tau_phi, "tau_phi", KindParameter, false},
    {vr_tau_theta, "tau_theta", KindParameter, false},
    {vr_g, "g", KindParameter, false},
    {vr_x0, "x0", KindParameter, false},
    {vr_y0, "y0", KindParameter, false},
    {vr_z0, "z0", KindParameter, false},
    {vr_psi0, "psi0", KindParameter, false},
    {vr_theta0, "theta0", KindParameter, false},
    {vr_phi0, "phi0", KindParameter, false},
    {vr_max_substep, "max_substep", KindParameter, false},
    {vr_phi_clamp, "phi_clamp", KindParameter, false},
    {vr_ownship_active, "ownship_active", KindParameter, true},
    {vr_x, "x", KindOutput, false},
    {vr_y, "y", KindOutput, false},
    {vr_z, "z", KindOutput, false},
    {vr_vx, "vx", KindOutput, false},
    {vr_vy, "vy", KindOutput, false},
    {vr_vz, "vz", KindOutput, false},
    {vr_psi, "psi", KindOutput, false},
    {vr_theta, "theta", KindOutput, false},
    {vr_phi, "phi", KindOutput, false},
    {vr_V_H, "V_H", KindOutput, false},
};

static const char *const TARGET_FIELD_NAMES[NUM_TARGET_FIELDS] = {
    "active", "x0", "y0", "z0", "vx0", "vy0", "vz0", "a", "b", "c",
    "x", "y", "z", "vx", "vy", "vz"};
static const char *const MANOEUVRE_FIELD_NAMES[NUM_MANOEUVRE_FIELDS] = {
    "at", "turn_rate", "vertical_rate", "accel"};

/* What a value reference names: kind, type and where its name comes from. */
typedef struct {
    Kind kind;
    bool isBoolean;
    bool isInteger;       /* the manoeuvre count */
    bool isString;        /* the track */
    int target;           /* 0-based slot, or -1 for an own-UAV variable */
    int field;            /* TargetField, TF_MANOEUVRES or a manoeuvre field, or -1 */
    const char *own_name; /* own-UAV variables: the name; targets: NULL */
} VariableInfo;

static Status check_settable(const ModelInstance *comp, const VariableInfo *info);

/* A manoeuvre field: its 0-based manoeuvre and quantity (ManoeuvreField). */
static bool manoeuvre_field(int field, int *j, int *q) {
    const int offset = field - MANOEUVRE_BASE;
    if (offset < 0 || offset >= NUM_MANOEUVRE_FIELDS * MAX_MANOEUVRES) {
        return false;
    }
    *j = offset / NUM_MANOEUVRE_FIELDS;
    *q = offset % NUM_MANOEUVRE_FIELDS;
    return true;
}

/* The printable name, written into buf when it must be formatted (a target's variable).
   Only error messages need it, so lookup() does not format it on every get and set. */
static const char *variable_name(const VariableInfo *info, char *buf, size_t size) {
    int j, q;
    if (info->own_name != NULL) {
        return info->own_name;
    }
    if (info->field == TF_MANOEUVRES) {
        snprintf(buf, size, "target%d_manoeuvres", info->target + 1);
    } else if (info->field == TF_TRACK) {
        snprintf(buf, size, "target%d_track", info->target + 1);
    } else if (manoeuvre_field(info->field, &j, &q)) {
        snprintf(buf, size, "target%d_m%d_%s", info->target + 1, j + 1,
                 MANOEUVRE_FIELD_NAMES[q]);
    } else {
        snprintf(buf, size, "target%d_%s", info->target + 1, TARGET_FIELD_NAMES[info->field]);
    }
    return buf;
}

/* Whether vr is in a target slot's range; then its 0-based slot and field. */
static bool target_field(unsigned vr, int *k, unsigned *field) {
    if (vr < VR_TARGET_BASE || vr >= VR_TARGET_BASE + NUM_TARGETS * VR_TARGET_STRIDE) {
        return false;
    }
    *k = (int)((vr - VR_TARGET_BASE) / VR_TARGET_STRIDE);
    *field = (vr - VR_TARGET_BASE) % VR_TARGET_STRIDE;
    return true;
}

static bool lookup_target(int k, unsigned field, VariableInfo *info) {
    int j, q;
    info->target = k;
    info->field = (int)field;
    info->own_name = NULL;
    info->isBoolean = false;
    info->isInteger = false;
    info->isString = false;
    if (field < NUM_TARGET_FIELDS) {
        info->kind = field >= tf_x ? KindOutput : KindParameter;
        info->isBoolean = field == tf_active;
        return true;
    }
    if (field == TF_TRACK) {
        info->kind = KindParameter;
        info->isString = true;
        return true;
    }
    if (field == TF_MANOEUVRES || manoeuvre_field((int)field, &j, &q)) {
        info->kind = KindParameter;
        info->isInteger = field == TF_MANOEUVRES;
        return true;
    }
    return false;
}

/* What value reference vr names (false: none). OWN is in increasing order of value
 * reference (tests/plant/test_model_description.py checks it), so an own variable is
 * found by bisection: every step reads a dozen outputs this way. */
static bool lookup(unsigned vr, VariableInfo *info) {
    size_t lo = 0, hi = sizeof(OWN) / sizeof(OWN[0]);
    int k;
    unsigned field;
    if (target_field(vr, &k, &field)) {
        return lookup_target(k, field, info);
    }
    while (lo < hi) {
        const size_t mid = lo + (hi - lo) / 2;
        if (OWN[mid].vr < vr) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    if (lo < sizeof(OWN) / sizeof(OWN[0]) && OWN[lo].vr == vr) {
        info->kind = OWN[lo].kind;
        info->isBoolean = OWN[lo].isBoolean;
        info->isInteger = false;
        info->isString = false;
        info->target = -1;
        info->field = -1;
        info->own_name = OWN[lo].name;
        return true;
    }
    return false;
}

void model_set_start_values(ModelData *M) {
    int k;

    M->phi_com = 0.0;
    M->theta_com = 0.0;

    M->V = DEFAULT_V;
    M->tau_phi = DEFAULT_tau_phi;
    M->tau_theta = DEFAULT_tau_theta;
    M->g = DEFAULT_g;
    M->x0 = DEFAULT_x0;
    M->y0 = DEFAULT_y0;
    M->z0 = DEFAULT_z0;
    M->psi0 = DEFAULT_psi0;
    M->theta0 = DEFAULT_theta0;
    M->phi0 = DEFAULT_phi0;
    M->max_substep = DEFAULT_max_substep;
    M->phi_clamp = DEFAULT_phi_clamp;
    M->ownship_active = true;

    for (k = 0; k < NUM_TARGETS; k++) {
        Target *T = &M->target[k];
        int i;
        int j;
        T->active = false;
        for (i = 0; i < 3; i++) {
            T->p0[i] = 0.0;
            T->v[i] = 0.0;
            T->axes[i] = TARGET_AXIS_DEFAULT;
        }
        T->n_manoeuvres = 0;
        for (j = 0; j < MAX_MANOEUVRES; j++) {
            for (i = 0; i < NUM_MANOEUVRE_FIELDS; i++) {
                T->manoeuvre[j][i] = 0.0;
            }
        }
    }
    model_reset_state(M);
}

void model_reset_state(ModelData *M) {
    int k;
    for (k = 0; k < NUM_TARGETS; k++) {
        Target *T = &M->target[k];
        T->s[0] = T->p0[0];
        T->s[1] = T->p0[1];
        T->s[2] = T->p0[2];
        T->s[3] = atan2(T->v[1], T->v[0]); /* course */
        T->s[4] = sqrt(T->v[0] * T->v[0] + T->v[1] * T->v[1]); /* horizontal speed */
    }
    M->x = M->x0;
    M->y = M->y0;
    M->z = M->z0;
    M->psi = M->psi0;
    M->phi = M->phi0;
    M->theta = M->theta0;
}

#define REQUIRE(cond, ...)             \
    do {                               \
        if (!(cond)) {                 \
            logError(comp, __VA_ARGS__); \
            status = Error;            \
        }                              \
    } while (0)

Status model_check_parameters(const ModelInstance *comp) {
    const ModelData *M = &comp->M;
    Status status = OK;
    int k, i;

    REQUIRE(M->V > 0.0, "V = %g m/s is not allowed: the speed must be > 0.", M->V);
    REQUIRE(M->tau_phi > 0.0, "tau_phi = %g s is not allowed: it must be > 0.", M->tau_phi);
    REQUIRE(M->tau_theta > 0.0, "tau_theta = %g s is not allowed: it must be > 0.",
            M->tau_theta);
    REQUIRE(M->g > 0.0, "g = %g m/s2 is not allowed: it must be > 0.", M->g);
    REQUIRE(M->max_substep > 0.0, "max_substep = %g s is not allowed: it must be > 0.",
            M->max_substep);
    REQUIRE(M->phi_clamp > 0.0 && M->phi_clamp < HALF_PI,
            "phi_clamp = %.17g rad is not allowed: it must be in (0, pi/2).", M->phi_clamp);
    REQUIRE(fabs(M->phi0) <= M->phi_clamp,
            "phi0 = %.17g rad is not allowed: |phi0| must not exceed phi_clamp = %.17g rad.",
            M->phi0, M->phi_clamp);
    REQUIRE(fabs(M->theta0) < HALF_PI,
            "theta0 = %.17g rad is not allowed: it must be in (-pi/2, pi/2).", M->theta0);
    if (status == OK) {
        const double tau = fmin(M->tau_phi, M->tau_theta);
        REQUIRE(M->max_substep <= MAX_SUBSTEP_PER_TAU * tau,
                "max_substep = %g s is too large for tau_phi = %g s, tau_theta = %g s: RK4 "
                "needs max_substep <= %g * min(tau_phi, tau_theta) = %g s.",
                M->max_substep, M->tau_phi, M->tau_theta, MAX_SUBSTEP_PER_TAU,
                MAX_SUBSTEP_PER_TAU * tau);
    }
    for (k = 0; k < NUM_TARGETS; k++) {
        const Target *T = &M->target[k];
        REQUIRE(T->n_manoeuvres >= 0 && T->n_manoeuvres <= MAX_MANOEUVRES,
                "target%d_manoeuvres = %d is not allowed: it must be in 0..%d.", k + 1,
                T->n_manoeuvres, MAX_MANOEUVRES);
        for (i = 1; i < T->n_manoeuvres && i < MAX_MANOEUVRES; i++) {
            REQUIRE(T->manoeuvre[i][mf_at] > T->manoeuvre[i - 1][mf_at],
                    "target%d_m%d_at = %.17g s is not allowed: manoeuvre times must increase "
                    "(target%d_m%d_at = %.17g s).",
                    k + 1, i + 1, T->manoeuvre[i][mf_at], k + 1, i, T->manoeuvre[i - 1][mf_at]);
        }
        for (i = 0; i < 3; i++) {
            const double s = M->target[k].axes[i];
            REQUIRE(s > 0.0,
                    "target%d_%s = %g m is not allowed: ellipsoid semi-axes must be > 0.",
                    k + 1, TARGET_FIELD_NAMES[tf_a + i], s);
        }
    }
    return status;
}

/* Heading reported in (-pi, pi]. */
static double wrap_pi(double angle) {
    double w = remainder(angle, 2.0 * PI);
    if (w <= -PI) {
        w += 2.0 * PI;
    }
    return w;
}

static double own_output(const ModelData *M, unsigned vr) {
    if (!M->ownship_active) {
        return 0.0;
    }
    switch (vr) {
    case vr_x: return M->x;
    case vr_y: return M->y;
    case vr_z: return M->z;
    case vr_vx: return M->V * cos(M->theta) * cos(M->psi);
    case vr_vy: return M->V * cos(M->theta) * sin(M->psi);
    case vr_vz: return M->V * sin(M->theta);
    case vr_psi: return wrap_pi(M->psi);
    case vr_theta: return M->theta;
    case vr_phi: return M->phi;
    case vr_V_H: return M->V * cos(M->theta); /* the horizontal speed */
    default: return 0.0; /* not reached: lookup() vetted vr */
    }
}

static double *own_parameter(ModelData *M, unsigned vr) {
    switch (vr) {
    case vr_phi_com: return &M->phi_com;
    case vr_theta_com: return &M->theta_com;
    case vr_V: return &M->V;
    case vr_tau_phi: return &M->tau_phi;
    case vr_tau_theta: return &M->tau_theta;
    case vr_g: return &M->g;
    case vr_x0: return &M->x0;
    case vr_y0: return &M->y0;
    case vr_z0: return &M->z0;
    case vr_psi0: return &M->psi0;
    case vr_theta0: return &M->theta0;
    case vr_phi0: return &M->phi0;
    case vr_max_substep: return &M->max_substep;
    case vr_phi_clamp: return &M->phi_clamp;
    default: return NULL;
    }
}

static double *target_parameter(ModelData *M, int k, int field) {
    Target *T = &M->target[k];
    int j, q;
    if (manoeuvre_field(field, &j, &q)) {
        return &T->manoeuvre[j][q];
    }
    if (field >= tf_x0 && field <= tf_z0) {
        return &T->p0[field - tf_x0];
    }
    if (field >= tf_vx0 && field <= tf_vz0) {
        return &T->v[field - tf_vx0];
    }
    if (field >= tf_a && field <= tf_c) {
        return &T->axes[field - tf_a];
    }
    return NULL;
}

/* The rates (turn [rad/s], vertical [m/s], acceleration [m/s2]) a target flies at time t:
 * those of the last manoeuvre started by t (within TIME_SLACK), else the start's. */
static int segment_at(const Target *T, double t) {
    const double slack = TIME_SLACK * fmax(1.0, fabs(t));
    int j = 0;
    while (j < T->n_manoeuvres && T->manoeuvre[j][mf_at] <= t + slack) {
        j++;
    }
    return j; /* 0: none yet; j: manoeuvre j (1-based) */
}

typedef struct {
    double turn_rate, vertical_rate, accel;
} Rates;

static Rates segment_rates(const Target *T, int segment) {
    Rates r = {0.0, T->v[2], 0.0};
    if (segment > 0) {
        const double *m = T->manoeuvre[segment - 1];
        r.turn_rate = m[mf_turn_rate];
        r.vertical_rate = m[mf_vertical_rate];
        r.accel = m[mf_accel];
    }
    return r;
}

static double target_output(const Target *T, int field, double t) {
    switch (field) {
    case tf_x: return T->s[0];
    case tf_y: return T->s[1];
    case tf_z: return T->s[2];
    case tf_vx: return T->s[4] * cos(T->s[3]);
    case tf_vy: return T->s[4] * sin(T->s[3]);
    default: return segment_rates(T, segment_at(T, t)).vertical_rate;
    }
}

static void target_derivatives(const void *ctx, double t, const double *s, double *ds) {
    const Rates *r = (const Rates *)ctx;
    (void)t;
    ds[0] = s[4] * cos(s[3]);
    ds[1] = s[4] * sin(s[3]);
    ds[2] = r->vertical_rate;
    ds[3] = r->turn_rate;
    ds[4] = r->accel;
}

/* [t0, t0 + h] cut at the manoeuvre times inside it; each piece n equal RK4 sub-steps of
 * at most max_substep, the rates of the piece's start held. */
void model_step_targets(ModelData *M, double t0, double h) {
    const double t1 = t0 + h;
    int k;
    for (k = 0; k < NUM_TARGETS; k++) {
        Target *T = &M->target[k];
        double start = t0;
        if (T->n_manoeuvres <= 0) {
            continue;
        }
        while (start < t1) {
            const int segment = segment_at(T, start);
            const Rates rates = segment_rates(T, segment);
            double end = t1;
            double n;
            if (segment < T->n_manoeuvres &&
                T->manoeuvre[segment][mf_at] < t1 - TIME_SLACK * fmax(1.0, fabs(t1))) {
                end = T->manoeuvre[segment][mf_at];
            }
            n = ceil((end - start) / M->max_substep - SUBSTEP_SLACK);
            solver_rk4_states(target_derivatives, &rates, T->s, NT, start, end - start,
                              n < 1.0 ? 1ul : (unsigned long)n);
            start = end;
        }
    }
}

/* A track's output at time t: interpolated inside the samples (linear, or cubic Hermite
 * with the samples' velocities), extrapolated at the end sample's velocity outside. */
static double track_output(const Track *tr, int field, double t) {
    const int w = tr->width, c = 1 + (field - tf_x) % 3;
    const bool velocity = field >= tf_vx;
    const double *d = tr->data;
    const int last = tr->n - 1;
    int lo = 0, hi = last;
    double dt, s, p0, p1;
    if (t < d[0] || t >= d[last * w] || tr->n == 1) {
        const int e = t < d[0] ? 0 : last;
        double v;
        if (w == 7) {
            v = d[e * w + c + 3];
        } else if (tr->n == 1) {
            v = 0.0;
        } else {
            const int a = e == 0 ? 0 : last - 1;
            v = (d[(a + 1) * w + c] - d[a * w + c]) / (d[(a + 1) * w] - d[a * w]);
        }
        return velocity ? v : d[e * w + c] + v * (t - d[e * w]);
    }
    while (hi - lo > 1) { /* d[lo] <= t < d[hi] */
        const int mid = lo + (hi - lo) / 2;
        if (d[mid * w] <= t) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    dt = d[hi * w] - d[lo * w];
    s = (t - d[lo * w]) / dt;
    p0 = d[lo * w + c];
    p1 = d[hi * w + c];
    if (w == 4) {
        return velocity ? (p1 - p0) / dt : p0 + (p1 - p0) * s;
    } else {
        const double v0 = d[lo * w + c + 3], v1 = d[hi * w + c + 3];
        const double s2 = s * s, s3 = s2 * s;
        if (velocity) {
            return (6.0 * s2 - 6.0 * s) / dt * p0 + (3.0 * s2 - 4.0 * s + 1.0) * v0 +
                   (6.0 * s - 6.0 * s2) / dt * p1 + (3.0 * s2 - 2.0 * s) * v1;
        }
        return (2.0 * s3 - 3.0 * s2 + 1.0) * p0 + (s3 - 2.0 * s2 + s) * dt * v0 +
               (3.0 * s2 - 2.0 * s3) * p1 + (s3 - s2) * dt * v1;
    }
}

void model_free_tracks(ModelInstance *comp) {
    int k;
    for (k = 0; k < NUM_TARGETS; k++) {
        Track *tr = &comp->track[k];
        if (tr->data != NULL) {
            comp->free(tr->data);
        }
        if (tr->text != NULL) {
            comp->free(tr->text);
        }
        tr->data = NULL;
        tr->text = NULL;
        tr->n = 0;
        tr->width = 0;
    }
}

/* Parse "t,x,y,z[,vx,vy,vz];..." (every sample the same width, t increasing). */
static Status parse_track(ModelInstance *comp, int k, const char *text, Track *out) {
    const size_t length = strlen(text);
    size_t n = 1, i;
    const char *p = text;
    int width = 0;
    double *data;
    if (length == 0) {
        out->n = 0;
        out->width = 0;
        out->data = NULL;
        return OK;
    }
    for (i = 0; i < length; i++) {
        n += text[i] == ';';
    }
    if (n > MAX_TRACK_SAMPLES) {
        logError(comp, "target%d_track has %lu samples, more than the %d accepted.", k + 1,
                 (unsigned long)n, MAX_TRACK_SAMPLES);
        return Error;
    }
    data = (double *)comp->alloc(n * 7, sizeof(double));
    if (data == NULL) {
        logError(comp, "target%d_track: out of memory for %lu samples.", k + 1, (unsigned long)n);
        return Error;
    }
    for (i = 0; i < n; i++) {
        int f = 0;
        for (;;) {
            char *end;
            const double v = strtod(p, &end);
            if (end == p || !isfinite(v) || f >= 7) {
                logError(comp, "target%d_track: sample %lu: expected a finite number at "
                         "\"%.20s\".", k + 1, (unsigned long)i + 1, p);
                comp->free(data);
                return Error;
            }
            data[i * 7 + (size_t)f++] = v;
            p = end;
            if (*p == ',') {
                p++;
                continue;
            }
            break;
        }
        if (width == 0) {
            width = f;
        }
        if ((f != 4 && f != 7) || f != width || (*p != ';' && *p != '\0')) {
            logError(comp, "target%d_track: sample %lu has %d values: every sample must have "
                     "4 (t, x, y, z) or 7 (and vx, vy, vz), as the first.", k + 1,
                     (unsigned long)i + 1, f);
            comp->free(data);
            return Error;
        }
        if (i > 0 && !(data[i * 7] > data[(i - 1) * 7])) {
            logError(comp, "target%d_track: sample %lu: t = %.17g s does not follow the "
                     "previous t = %.17g s.", k + 1, (unsigned long)i + 1, data[i * 7],
                     data[(i - 1) * 7]);
            comp->free(data);
            return Error;
        }
        if (*p == ';') {
            p++;
        }
    }
    /* packed to the width */
    for (i = 0; i < n; i++) {
        int f;
        for (f = 0; f < width; f++) {
            data[i * (size_t)width + (size_t)f] = data[i * 7 + (size_t)f];
        }
    }
    out->n = (int)n;
    out->width = width;
    out->data = data;
    return OK;
}

Status model_get_string(const ModelInstance *comp, unsigned vr, const char **value) {
    VariableInfo info;
    if (!lookup(vr, &info) || !info.isString) {
        logError(comp, "There is no String variable with value reference %u.", vr);
        return Error;
    }
    *value = comp->track[info.target].text != NULL ? comp->track[info.target].text : "";
    return OK;
}

Status model_set_string(ModelInstance *comp, unsigned vr, const char *value) {
    VariableInfo info;
    Track parsed, *tr;
    char *copy;
    size_t length;
    if (!lookup(vr, &info) || !info.isString) {
        logError(comp, "There is no String variable with value reference %u.", vr);
        return Error;
    }
    if (check_settable(comp, &info) != OK) {
        return Error;
    }
    if (value == NULL) {
        logError(comp, "target%d_track: the value is NULL.", info.target + 1);
        return Error;
    }
    if (parse_track(comp, info.target, value, &parsed) != OK) {
        return Error;
    }
    length = strlen(value);
    copy = (char *)comp->alloc(length + 1, 1);
    if (copy == NULL) {
        if (parsed.data != NULL) {
            comp->free(parsed.data);
        }
        logError(comp, "target%d_track: out of memory.", info.target + 1);
        return Error;
    }
    memcpy(copy, value, length + 1);
    tr = &comp->track[info.target];
    if (tr->data != NULL) {
        comp->free(tr->data);
    }
    if (tr->text != NULL) {
        comp->free(tr->text);
    }
    *tr = parsed;
    tr->text = copy;
    return OK;
}

/* Target slot k's output field (tf_x .. tf_vz) at the FMU time. */
static double target_value(const ModelInstance *comp, int k, int field) {
    const Target *T = &comp->M.target[k];
    const int i = (field - tf_x) % 3;
    if (comp->track[k].n > 0) {
        return track_output(&comp->track[k], field, comp->time);
    }
    if (T->n_manoeuvres > 0) {
        return target_output(T, field, comp->time);
    }
    /* exact constant-velocity motion from the start time: p0 + v (t - t_start), inactive
       slots too */
    return field <= tf_z ? T->p0[i] + T->v[i] * (comp->time - comp->startTime) : T->v[i];
}

/* the own outputs are value references vr_x .. vr_V_H, one after the other */
typedef char own_outputs_are_contiguous[vr_V_H - vr_x == 9 ? 1 : -1];

Status model_get_float64(const ModelInstance *comp, unsigned vr, double *value) {
    VariableInfo info;
    int k;
    unsigned field;
    /* the outputs an importer reads every step go straight to their values */
    if (vr >= vr_x && vr <= vr_V_H) {
        *value = own_output(&comp->M, vr);
        return OK;
    }
    if (target_field(vr, &k, &field) && field >= tf_x && field <= tf_vz) {
        *value = target_value(comp, k, (int)field);
        return OK;
    }
    if (!lookup(vr, &info) || info.isBoolean || info.isInteger || info.isString) {
        logError(comp, "There is no Float64 variable with value reference %u.", vr);
        return Error;
    }
    if (info.kind == KindIndependent) {
        *value = comp->time;
    } else if (info.target >= 0) {
        /* the slot helpers are shared with the setters; this path only reads */
        *value = *target_parameter((ModelData *)&comp->M, info.target, info.field);
    } else {
        *value = *own_parameter((ModelData *)&comp->M, vr);
    }
    return OK;
}

/* Checks common to both types: may this variable be set now? */
static Status check_settable(const ModelInstance *comp, const VariableInfo *info) {
    char name[32];
    if (info->kind == KindOutput || info->kind == KindIndependent) {
        logError(comp, "%s is %s and cannot be set.", variable_name(info, name, sizeof(name)),
                 info->kind == KindOutput ? "an output" : "the independent variable");
        return Error;
    }
    if (info->kind == KindParameter && comp->mode != ModeInstantiated &&
        comp->mode != ModeInitialization) {
        logError(comp, "%s is a fixed parameter: set it before exiting initialization mode.",
                 variable_name(info, name, sizeof(name)));
        return Error;
    }
    return OK;
}

Status model_set_float64(ModelInstance *comp, unsigned vr, double value) {
    VariableInfo info;
    double *slot;
    if (!lookup(vr, &info) || info.isBoolean || info.isInteger || info.isString) {
        logError(comp, "There is no Float64 variable with value reference %u.", vr);
        return Error;
    }
    if (check_settable(comp, &info) != OK) {
        return Error;
    }
    if (!isfinite(value)) {
        char name[32];
        logError(comp, "%s = %g is not allowed: values must be finite.",
                 variable_name(&info, name, sizeof(name)), value);
        return Error;
    }
    if (vr == vr_theta_com && !(fabs(value) < HALF_PI)) {
        logError(comp,
                 "theta_com = %.17g rad is not allowed: it must be in (-pi/2, pi/2), where "
                 "the horizontal speed V cos(theta) is positive.",
                 value);
        return Error;
    }
    slot = info.target >= 0 ? target_parameter(&comp->M, info.target, info.field)
                            : own_parameter(&comp->M, vr);
    *slot = value;
    if (info.kind == KindParameter) {
        model_reset_state(&comp->M);
    }
    return OK;
}

Status model_get_int32(const ModelInstance *comp, unsigned vr, int *value) {
    VariableInfo info;
    if (!lookup(vr, &info) || !info.isInteger) {
        logError(comp, "There is no Integer variable with value reference %u.", vr);
        return Error;
    }
    *value = comp->M.target[info.target].n_manoeuvres;
    return OK;
}

Status model_set_int32(ModelInstance *comp, unsigned vr, int value) {
    VariableInfo info;
    if (!lookup(vr, &info) || !info.isInteger) {
        logError(comp, "There is no Integer variable with value reference %u.", vr);
        return Error;
    }
    if (check_settable(comp, &info) != OK) {
        return Error;
    }
    if (value < 0 || value > MAX_MANOEUVRES) {
        logError(comp, "target%d_manoeuvres = %d is not allowed: it must be in 0..%d.",
                 info.target + 1, value, MAX_MANOEUVRES);
        return Error;
    }
    comp->M.target[info.target].n_manoeuvres = value;
    model_reset_state(&comp->M);
    return OK;
}

Status model_get_boolean(const ModelInstance *comp, unsigned vr, bool *value) {
    VariableInfo info;
    if (!lookup(vr, &info) || !info.isBoolean) {
        logError(comp, "There is no Boolean variable with value reference %u.", vr);
        return Error;
    }
    *value = info.target >= 0 ? comp->M.target[info.target].active : comp->M.ownship_active;
    return OK;
}

Status model_set_boolean(ModelInstance *comp, unsigned vr, bool value) {
    VariableInfo info;
    if (!lookup(vr, &info) || !info.isBoolean) {
        logError(comp, "There is no Boolean variable with value reference %u.", vr);
        return Error;
    }
    if (check_settable(comp, &info) != OK) {
        return Error;
    }
    if (info.target >= 0) {
        comp->M.target[info.target].active = value;
    } else {
        comp->M.ownship_active = value;
    }
    return OK;
}

bool model_is_frozen(const ModelData *M) {
    return !M->ownship_active;
}

double model_max_substep(const ModelData *M) {
    return M->max_substep;
}

void model_get_states(const ModelData *M, double s[NX]) {
    s[0] = M->x;
    s[1] = M->y;
    s[2] = M->z;
    s[3] = M->psi;
    s[4] = M->phi;
    s[5] = M->theta;
}

void model_set_states(ModelData *M, const double s[NX]) {
    M->x = s[0];
    M->y = s[1];
    M->z = s[2];
    M->psi = s[3];
    M->phi = s[4];
    M->theta = s[5];
}

void model_derivatives(const ModelData *M, double t, const double s[NX], double ds[NX]) {
    const double psi = s[3], phi = s[4], theta = s[5];
    const double vh = M->V * cos(theta); /* > 0: |theta| < pi/2 is kept by the checks */
    /* the commanded bank is clamped to +-phi_clamp; the lag then keeps |phi| <= phi_clamp */
    const double phi_cmd = fmax(-M->phi_clamp, fmin(M->phi_clamp, M->phi_com));
    (void)t;
    ds[0] = vh * cos(psi);
    ds[1] = vh * sin(psi);
    ds[2] = M->V * sin(theta);
    ds[3] = M->g * tan(phi) / vh;
    ds[4] = (phi_cmd - phi) / M->tau_phi;
    ds[5] = (M->theta_com - theta) / M->tau_theta;
}
