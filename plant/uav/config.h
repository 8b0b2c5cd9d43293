/* UAVPlant: value references and model data.
 *
 * The equations, the state order and the variable table are in readme.md.
 * Value references are unique across all types (FMI 3 requires it; FMI 2 allows it),
 * and the FMI2.xml / FMI3.xml descriptions must agree with this file (a test checks).
 */
#ifndef config_h
#define config_h

#include <stdbool.h>

#include "plant_constants.h" /* generated from plant/constants.py at build time */

#define MODEL_IDENTIFIER UAVPlant
#define MODEL_IDENTIFIER_STRING "UAVPlant"

/* NUM_TARGETS (plant_constants.h): target slots; names are 1-based: target1_x ... */
#define NX 6           /* continuous states, in this order: x, y, z, psi, phi, theta */

/* Value references of the own-UAV variables and of time. */
typedef enum {
    vr_time = 0,

    /* inputs [rad] */
    vr_phi_com = 1,
    vr_theta_com = 2,

    /* own-UAV parameters (fixed) */
    vr_V = 10,
    vr_tau_phi = 11,
    vr_tau_theta = 12,
    vr_g = 13,
    vr_x0 = 14,
    vr_y0 = 15,
    vr_z0 = 16,
    vr_psi0 = 17,
    vr_theta0 = 18,
    vr_phi0 = 19,
    vr_max_substep = 20,
    vr_phi_clamp = 21,
    vr_ownship_active = 22, /* Boolean */

    /* own-UAV outputs */
    vr_x = 30,
    vr_y = 31,
    vr_z = 32,
    vr_vx = 33,
    vr_vy = 34,
    vr_vz = 35,
    vr_psi = 36,
    vr_theta = 37,
    vr_phi = 38,
    vr_V_H = 39
} ValueReference;

/* Target k (1..NUM_TARGETS), field f: value reference
 * VR_TARGET_BASE + VR_TARGET_STRIDE * (k - 1) + f, e.g. target3_x = 310
 * (VR_TARGET_BASE, VR_TARGET_STRIDE: plant_constants.h). */

typedef enum {
    /* parameters (fixed) */
    tf_active = 0, /* Boolean */
    tf_x0 = 1,
    tf_y0 = 2,
    tf_z0 = 3,
    tf_vx0 = 4,
    tf_vy0 = 5,
    tf_vz0 = 6,
    tf_a = 7,
    tf_b = 8,
    tf_c = 9,
    /* outputs */
    tf_x = 10,
    tf_y = 11,
    tf_z = 12,
    tf_vx = 13,
    tf_vy = 14,
    tf_vz = 15
} TargetField;

#define NUM_TARGET_FIELDS 16

/* Target fields past the table above: the manoeuvre count target{k}_manoeuvres (Integer,
 * field TF_MANOEUVRES) and manoeuvre j = 1..MAX_MANOEUVRES, quantity q (ManoeuvreField)
 * at field MANOEUVRE_BASE + NUM_MANOEUVRE_FIELDS * (j - 1) + q: target{k}_m{j}_at ... */
typedef enum { mf_at = 0, mf_turn_rate = 1, mf_vertical_rate = 2, mf_accel = 3 } ManoeuvreField;

#define NT 5 /* states of a manoeuvring target: x, y, z, course chi, horizontal speed */

/* One target slot: constant velocity, or manoeuvres from given times on (readme.md);
 * ellipsoid aligned with x, y, z. */
typedef struct {
    bool active;
    double p0[3];   /* position at the start time [m] */
    double v[3];    /* velocity at the start time [m/s] */
    double axes[3]; /* semi-axes a, b, c [m] */
    int n_manoeuvres;
    /* at [s], turn_rate [rad/s], vertical_rate [m/s], accel [m/s2] */
    double manoeuvre[MAX_MANOEUVRES][NUM_MANOEUVRE_FIELDS];
    double s[NT]; /* state, when n_manoeuvres > 0 */
} Target;

typedef struct {
    /* inputs */
    double phi_com;   /* commanded bank [rad] */
    double theta_com; /* commanded flight-path (pitch) angle [rad] */

    /* own-UAV parameters */
    double V;           /* speed [m/s] */
    double tau_phi;     /* bank lag time constant [s] */
    double tau_theta;   /* pitch lag time constant [s] */
    double g;           /* gravity [m/s2] */
    double x0, y0, z0;  /* initial position [m] */
    double psi0;        /* initial heading from +x, counter-clockwise [rad] */
    double theta0;      /* initial flight-path angle, positive up [rad] */
    double phi0;        /* initial bank [rad] */
    double max_substep; /* largest RK4 sub-step [s] */
    double phi_clamp;   /* |bank| limit, in (0, pi/2) [rad] */
    bool ownship_active;

    Target target[NUM_TARGETS];

    /* continuous state; psi is integrated unwrapped */
    double x, y, z, psi, phi, theta;
} ModelData;

#endif /* config_h */
