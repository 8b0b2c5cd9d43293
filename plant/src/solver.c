/* Fixed-step classical Runge-Kutta (RK4) over the model's continuous states.
 *
 * The step [t0, t0 + h] is cut into n equal sub-steps; sub-step i starts at
 * t0 + i * (h / n), computed from the index, never by summing sub-step sizes. The own
 * UAV and the manoeuvring targets are integrated by the same code.
 */
#include "model.h"

void solver_rk4_states(Derivatives f, const void *ctx, double *s, int nx, double t0, double h,
                       unsigned long n) {
    const double dt = h / (double)n;
    double k1[SOLVER_MAX_STATES], k2[SOLVER_MAX_STATES], k3[SOLVER_MAX_STATES];
    double k4[SOLVER_MAX_STATES], tmp[SOLVER_MAX_STATES];
    unsigned long i;
    int j;

    for (i = 0; i < n; i++) {
        const double t = t0 + (double)i * dt;
        f(ctx, t, s, k1);
        for (j = 0; j < nx; j++) tmp[j] = s[j] + 0.5 * dt * k1[j];
        f(ctx, t + 0.5 * dt, tmp, k2);
        for (j = 0; j < nx; j++) tmp[j] = s[j] + 0.5 * dt * k2[j];
        f(ctx, t + 0.5 * dt, tmp, k3);
        for (j = 0; j < nx; j++) tmp[j] = s[j] + dt * k3[j];
        f(ctx, t + dt, tmp, k4);
        for (j = 0; j < nx; j++) {
            s[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
    }
}

static void own_derivatives(const void *ctx, double t, const double *s, double *ds) {
    model_derivatives((const ModelData *)ctx, t, s, ds);
}

void solver_rk4(ModelData *M, double t0, double h, unsigned long n) {
    double s[NX];
    model_get_states(M, s);
    solver_rk4_states(own_derivatives, M, s, NX, t0, h, n);
    model_set_states(M, s);
}
