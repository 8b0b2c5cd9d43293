/* The interface between the FMI glue (fmi2Functions.c, fmi3Functions.c), the shared
 * co-simulation core (cosimulation.c), the solver (solver.c) and the model (model.c).
 * Only model.c knows the physics; only the fmi*Functions.c files know FMI types.
 */
#ifndef model_h
#define model_h

#include <stdbool.h>
#include <stddef.h>

#include "config.h"

/* Same numbering as fmi2Status and fmi3Status. */
typedef enum { OK = 0, Warning = 1, Discard = 2, Error = 3, Fatal = 4 } Status;

typedef enum {
    ModeInstantiated,
    ModeInitialization,
    ModeStep,
    ModeTerminated,
    ModeFailed /* after an error: only reset, free, set/free FMU state are allowed */
} Mode;

struct ModelInstance;

/* Delivers one formatted message to the importer's logger. */
typedef void (*LogSink)(const struct ModelInstance *comp, Status status, const char *category,
                        const char *message);
typedef void *(*AllocFn)(size_t count, size_t size);
typedef void (*FreeFn)(void *ptr);

typedef struct ModelInstance {
    char *instanceName;
    void *environment; /* owned by the FMI glue (callbacks, instance environment) */
    LogSink logSink;
    AllocFn alloc;
    FreeFn free;
    bool loggingOn;
    Mode mode;
    double startTime; /* [s] */
    double time;      /* [s]: startTime, then currentCommunicationPoint + h of the last step */
    ModelData M;
} ModelInstance;

/* cosimulation.c: the state machine shared by FMI 2 and FMI 3 */
ModelInstance *instance_create(const char *instanceName, const char *token,
                               const char *expectedToken, void *environment, LogSink logSink,
                               AllocFn alloc, FreeFn dealloc, bool loggingOn);
void instance_free(ModelInstance *comp);
void logError(const ModelInstance *comp, const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
Status instance_reset(ModelInstance *comp);
Status instance_enter_initialization(ModelInstance *comp, double startTime, const char *caller);
Status instance_exit_initialization(ModelInstance *comp, const char *caller);
Status instance_terminate(ModelInstance *comp, const char *caller);
Status instance_do_step(ModelInstance *comp, double currentCommunicationPoint,
                        double communicationStepSize, const char *caller);
Status instance_get_float64(ModelInstance *comp, const unsigned *vr, size_t nvr, double *value,
                            const char *caller);
Status instance_set_float64(ModelInstance *comp, const unsigned *vr, size_t nvr,
                            const double *value, const char *caller);
Status instance_get_boolean(ModelInstance *comp, const unsigned *vr, size_t nvr, bool *value,
                            const char *caller);
Status instance_set_boolean(ModelInstance *comp, const unsigned *vr, size_t nvr,
                            const bool *value, const char *caller);
Status instance_get_int32(ModelInstance *comp, const unsigned *vr, size_t nvr, int *value,
                          const char *caller);
Status instance_set_int32(ModelInstance *comp, const unsigned *vr, size_t nvr,
                          const int *value, const char *caller);
Status instance_no_variables(ModelInstance *comp, size_t nvr, const char *typeName,
                             const char *caller);
Status instance_unsupported(ModelInstance *comp, const char *caller, const char *why);

/* FMU state: an opaque copy of everything the instance holds but its callbacks. */
Status instance_get_state(ModelInstance *comp, void **state, const char *caller);
Status instance_set_state(ModelInstance *comp, const void *state, const char *caller);
Status instance_free_state(ModelInstance *comp, void **state);
size_t instance_serialized_size(void);
Status instance_serialize(ModelInstance *comp, const void *state, unsigned char *bytes,
                          size_t size, const char *caller);
Status instance_deserialize(ModelInstance *comp, const unsigned char *bytes, size_t size,
                            void **state, const char *caller);

/* model.c: start values, variable access, parameter checks, derivatives */
void model_set_start_values(ModelData *M);
void model_reset_state(ModelData *M); /* state := initial values from the parameters */
Status model_check_parameters(const ModelInstance *comp);
Status model_get_float64(const ModelInstance *comp, unsigned vr, double *value);
Status model_set_float64(ModelInstance *comp, unsigned vr, double value);
Status model_get_boolean(const ModelInstance *comp, unsigned vr, bool *value);
Status model_set_boolean(ModelInstance *comp, unsigned vr, bool value);
Status model_get_int32(const ModelInstance *comp, unsigned vr, int *value);
Status model_set_int32(ModelInstance *comp, unsigned vr, int value);
/* the manoeuvring targets over [t0, t0 + h] (FMU time); the others need no integration */
void model_step_targets(ModelData *M, double t0, double h);
bool model_is_frozen(const ModelData *M); /* no integration (own UAV inactive) */
double model_max_substep(const ModelData *M);
void model_get_states(const ModelData *M, double s[NX]);
void model_set_states(ModelData *M, const double s[NX]);
void model_derivatives(const ModelData *M, double t, const double s[NX], double ds[NX]);

/* solver.c: n classical RK4 sub-steps of size h/n; sub-step i starts at t0 + i*(h/n).
 * solver_rk4_states integrates nx <= SOLVER_MAX_STATES states s' = f(ctx, t, s);
 * solver_rk4 the own UAV's (model_derivatives). */
#define SOLVER_MAX_STATES 8
typedef void (*Derivatives)(const void *ctx, double t, const double *s, double *ds);
void solver_rk4_states(Derivatives f, const void *ctx, double *s, int nx, double t0, double h,
                       unsigned long n);
void solver_rk4(ModelData *M, double t0, double h, unsigned long n);

#endif /* model_h */
