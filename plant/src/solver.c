/* Fixed-step classical Runge-Kutta (RK4) over the model's continuous states.
 *
 * The step [t0, t0 + h] is cut into n equal sub-steps; sub-step i starts at
 * t0 + i * (h / n), computed from the index, never by summing sub-step sizes.
 */
#include "model.h"

void solver_rk4(ModelData *M, double t0, double h, unsigned long n) {
    const double dt = h / (double)n;
    double s[NX], k1[NX], k2[NX], k3[NX], k4[NX], tmp[NX];
    unsigned long i;
    int j;

    model_get_states(M, s);
    for (i = 0; i < n; i++) {
        const double t = t0 + (double)i * dt;
        model_derivatives(M, t, s, k1);
        for (j = 0; j < NX; j++) tmp[j] = s[j] + 0.5 * dt * k1[j];
        model_derivatives(M, t + 0.5 * dt, tmp, k2);
        for (j = 0; j < NX; j++) tmp[j] = s[j] + 0.5 * dt * k2[j];
        model_derivatives(M, t + 0.5 * dt, tmp, k3);
        for (j = 0; j < NX; j++) tmp[j] = s[j] + dt * k3[j];
        model_derivatives(M, t + dt, tmp, k4);
        for (j = 0; j < NX; j++) {
            s[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
    }
    model_set_states(M, s);
}
