/* The co-simulation core shared by the FMI 2 and FMI 3 glue: the instance's life cycle,
 * the checks of each call against the current mode, doStep and the FMU state.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "model.h"

#define MESSAGE_SIZE 1024

/* FMU_MAX_SUBSTEPS (most RK4 sub-steps one doStep may take) and SUBSTEP_SLACK come
 * from plant_constants.h, generated from plant/constants.py. */

#define MASK(mode) (1u << (unsigned)(mode))
#define ANY_MODE 0xffu

static const char *const MODE_NAMES[] = {"instantiated", "initialization", "step",
                                         "terminated", "error"};

void logError(const ModelInstance *comp, const char *format, ...) {
    char message[MESSAGE_SIZE];
    va_list args;
    if (comp == NULL || comp->logSink == NULL) {
        return;
    }
    va_start(args, format);
    vsnprintf(message, sizeof(message), format, args);
    va_end(args);
    comp->logSink(comp, Error, "logStatusError", message);
}

static bool allowed(ModelInstance *comp, unsigned modes, const char *caller) {
    if (comp == NULL) {
        return false;
    }
    if ((MASK(comp->mode) & modes) == 0) {
        if (comp->mode == ModeFailed) {
            logError(comp, "%s is not allowed after an error; reset the instance or restore "
                           "a saved FMU state.", caller);
        } else {
            logError(comp, "%s is not allowed in %s mode.", caller, MODE_NAMES[comp->mode]);
        }
        return false;
    }
    return true;
}

ModelInstance *instance_create(const char *instanceName, const char *token,
                               const char *expectedToken, void *environment, LogSink logSink,
                               AllocFn alloc, FreeFn dealloc, bool loggingOn) {
    ModelInstance *comp;
    size_t length;
    if (alloc == NULL || dealloc == NULL) {
        return NULL;
    }
    comp = (ModelInstance *)alloc(1, sizeof(ModelInstance));
    if (comp == NULL) {
        return NULL;
    }
    comp->environment = environment;
    comp->logSink = logSink;
    comp->alloc = alloc;
    comp->free = dealloc;
    comp->loggingOn = loggingOn;
    length = instanceName ? strlen(instanceName) : 0;
    comp->instanceName = (char *)alloc(length + 1, 1);
    if (comp->instanceName == NULL) {
        dealloc(comp);
        return NULL;
    }
    if (length > 0) {
        memcpy(comp->instanceName, instanceName, length);
    }
    comp->instanceName[length] = '\0';

    if (token == NULL || strcmp(token, expectedToken) != 0) {
        logError(comp,
                 "The instantiation token (GUID) \"%s\" does not match the binary's \"%s\": "
                 "the modelDescription.xml and the binary come from different builds.",
                 token ? token : "(null)", expectedToken);
        instance_free(comp);
        return NULL;
    }
    model_set_start_values(&comp->M);
    comp->mode = ModeInstantiated;
    comp->startTime = 0.0;
    comp->time = 0.0;
    return comp;
}

void instance_free(ModelInstance *comp) {
    if (comp == NULL) {
        return;
    }
    comp->free(comp->instanceName);
    comp->free(comp);
}

Status instance_reset(ModelInstance *comp) {
    if (comp == NULL) {
        return Error;
    }
    model_set_start_values(&comp->M);
    comp->mode = ModeInstantiated;
    comp->startTime = 0.0;
    comp->time = 0.0;
    return OK;
}

Status instance_enter_initialization(ModelInstance *comp, double startTime, const char *caller) {
    if (!allowed(comp, MASK(ModeInstantiated), caller)) {
        return Error;
    }
    if (!isfinite(startTime)) {
        logError(comp, "%s: startTime = %g s is not allowed: it must be finite.", caller,
                 startTime);
        return Error;
    }
    comp->startTime = startTime;
    comp->time = startTime;
    comp->mode = ModeInitialization;
    return OK;
}

Status instance_exit_initialization(ModelInstance *comp, const char *caller) {
    if (!allowed(comp, MASK(ModeInitialization), caller)) {
        return Error;
    }
    if (model_check_parameters(comp) != OK) {
        comp->mode = ModeFailed;
        return Error;
    }
    model_reset_state(&comp->M);
    comp->mode = ModeStep;
    return OK;
}

Status instance_terminate(ModelInstance *comp, const char *caller) {
    if (!allowed(comp, MASK(ModeStep) | MASK(ModeFailed), caller)) {
        return Error;
    }
    comp->mode = ModeTerminated;
    return OK;
}

static bool states_finite(const ModelData *M) {
    double s[NX];
    int j;
    model_get_states(M, s);
    for (j = 0; j < NX; j++) {
        if (!isfinite(s[j])) {
            return false;
        }
    }
    return true;
}

Status instance_do_step(ModelInstance *comp, double currentCommunicationPoint,
                        double communicationStepSize, const char *caller) {
    const double h = communicationStepSize;
    if (!allowed(comp, MASK(ModeStep), caller)) {
        return Error;
    }
    if (!(h > 0.0) || !isfinite(h)) {
        logError(comp, "%s: communicationStepSize = %g s is not allowed: it must be > 0.",
                 caller, h);
        return Error;
    }
    if (!isfinite(currentCommunicationPoint) ||
        fabs(currentCommunicationPoint - comp->time) >
            TIME_SLACK * fmax(1.0, fabs(comp->time))) {
        logError(comp,
                 "%s: currentCommunicationPoint = %.17g s does not match the FMU time "
                 "%.17g s (the end of the previous step).",
                 caller, currentCommunicationPoint, comp->time);
        return Error;
    }
    if (!model_is_frozen(&comp->M)) {
        const double ratio = h / model_max_substep(&comp->M);
        unsigned long n;
        if (ratio > FMU_MAX_SUBSTEPS) {
            logError(comp,
                     "%s: communicationStepSize = %g s would need more than %g sub-steps "
                     "of max_substep = %g s.",
                     caller, h, FMU_MAX_SUBSTEPS, model_max_substep(&comp->M));
            return Error;
        }
        n = (unsigned long)ceil(ratio - SUBSTEP_SLACK);
        if (n < 1) {
            n = 1;
        }
        solver_rk4(&comp->M, currentCommunicationPoint, h, n);
        if (!states_finite(&comp->M)) {
            logError(comp, "%s: the state became non-finite in the step from t = %.17g s.",
                     caller, currentCommunicationPoint);
            comp->mode = ModeFailed;
            return Error;
        }
    }
    model_step_targets(&comp->M, currentCommunicationPoint, h);
    comp->time = currentCommunicationPoint + h;
    return OK;
}

static bool arrays_given(ModelInstance *comp, const void *vr, size_t nvr, const void *value,
                         const char *caller) {
    if (nvr > 0 && (vr == NULL || value == NULL)) {
        logError(comp, "%s: the value reference or value array is NULL.", caller);
        return false;
    }
    return true;
}

Status instance_get_float64(ModelInstance *comp, const unsigned *vr, size_t nvr, double *value,
                            const char *caller) {
    size_t i;
    if (!allowed(comp, ANY_MODE, caller) || !arrays_given(comp, vr, nvr, value, caller)) {
        return Error;
    }
    for (i = 0; i < nvr; i++) {
        if (model_get_float64(comp, vr[i], &value[i]) != OK) {
            return Error;
        }
    }
    return OK;
}

Status instance_set_float64(ModelInstance *comp, const unsigned *vr, size_t nvr,
                            const double *value, const char *caller) {
    size_t i;
    const unsigned modes = MASK(ModeInstantiated) | MASK(ModeInitialization) | MASK(ModeStep);
    if (!allowed(comp, modes, caller) || !arrays_given(comp, vr, nvr, value, caller)) {
        return Error;
    }
    for (i = 0; i < nvr; i++) {
        if (model_set_float64(comp, vr[i], value[i]) != OK) {
            return Error;
        }
    }
    return OK;
}

Status instance_get_boolean(ModelInstance *comp, const unsigned *vr, size_t nvr, bool *value,
                            const char *caller) {
    size_t i;
    if (!allowed(comp, ANY_MODE, caller) || !arrays_given(comp, vr, nvr, value, caller)) {
        return Error;
    }
    for (i = 0; i < nvr; i++) {
        if (model_get_boolean(comp, vr[i], &value[i]) != OK) {
            return Error;
        }
    }
    return OK;
}

Status instance_set_boolean(ModelInstance *comp, const unsigned *vr, size_t nvr,
                            const bool *value, const char *caller) {
    size_t i;
    const unsigned modes = MASK(ModeInstantiated) | MASK(ModeInitialization) | MASK(ModeStep);
    if (!allowed(comp, modes, caller) || !arrays_given(comp, vr, nvr, value, caller)) {
        return Error;
    }
    for (i = 0; i < nvr; i++) {
        if (model_set_boolean(comp, vr[i], value[i]) != OK) {
            return Error;
        }
    }
    return OK;
}

Status instance_get_int32(ModelInstance *comp, const unsigned *vr, size_t nvr, int *value,
                          const char *caller) {
    size_t i;
    if (!allowed(comp, ANY_MODE, caller) || !arrays_given(comp, vr, nvr, value, caller)) {
        return Error;
    }
    for (i = 0; i < nvr; i++) {
        if (model_get_int32(comp, vr[i], &value[i]) != OK) {
            return Error;
        }
    }
    return OK;
}

Status instance_set_int32(ModelInstance *comp, const unsigned *vr, size_t nvr,
                          const int *value, const char *caller) {
    size_t i;
    const unsigned modes = MASK(ModeInstantiated) | MASK(ModeInitialization) | MASK(ModeStep);
    if (!allowed(comp, modes, caller) || !arrays_given(comp, vr, nvr, value, caller)) {
        return Error;
    }
    for (i = 0; i < nvr; i++) {
        if (model_set_int32(comp, vr[i], value[i]) != OK) {
            return Error;
        }
    }
    return OK;
}

Status instance_no_variables(ModelInstance *comp, size_t nvr, const char *typeName,
                             const char *caller) {
    if (comp == NULL) {
        return Error;
    }
    if (nvr == 0) {
        return OK;
    }
    logError(comp, "%s: this FMU has no %s variables.", caller, typeName);
    return Error;
}

Status instance_unsupported(ModelInstance *comp, const char *caller, const char *why) {
    logError(comp, "%s is not supported: %s", caller, why);
    return Error;
}

/* ---- FMU state ---- */

#define STATE_MAGIC 0x55415653u /* "UAVS" */
#define STATE_VERSION 1u

typedef struct {
    unsigned magic;
    unsigned version;
    unsigned size;
    Mode mode;
    double startTime;
    double time;
    ModelData M;
} SavedState;

Status instance_get_state(ModelInstance *comp, void **state, const char *caller) {
    SavedState *saved;
    if (!allowed(comp, ANY_MODE, caller)) {
        return Error;
    }
    if (state == NULL) {
        logError(comp, "%s: the FMU state pointer is NULL.", caller);
        return Error;
    }
    saved = (SavedState *)*state; /* a state passed back in is overwritten */
    if (saved == NULL) {
        saved = (SavedState *)comp->alloc(1, sizeof(SavedState));
        if (saved == NULL) {
            logError(comp, "%s: out of memory.", caller);
            return Error;
        }
    }
    saved->magic = STATE_MAGIC;
    saved->version = STATE_VERSION;
    saved->size = (unsigned)sizeof(SavedState);
    saved->mode = comp->mode;
    saved->startTime = comp->startTime;
    saved->time = comp->time;
    memcpy(&saved->M, &comp->M, sizeof(ModelData));
    *state = saved;
    return OK;
}

static bool state_valid(const SavedState *saved) {
    return saved->magic == STATE_MAGIC && saved->version == STATE_VERSION &&
           saved->size == sizeof(SavedState) && (unsigned)saved->mode <= (unsigned)ModeFailed;
}

Status instance_set_state(ModelInstance *comp, const void *state, const char *caller) {
    const SavedState *saved = (const SavedState *)state;
    if (!allowed(comp, ANY_MODE, caller)) {
        return Error;
    }
    if (saved == NULL || !state_valid(saved)) {
        logError(comp, "%s: the FMU state is NULL or was not made by this FMU.", caller);
        return Error;
    }
    comp->mode = saved->mode;
    comp->startTime = saved->startTime;
    comp->time = saved->time;
    memcpy(&comp->M, &saved->M, sizeof(ModelData));
    return OK;
}

Status instance_free_state(ModelInstance *comp, void **state) {
    if (comp == NULL) {
        return Error;
    }
    if (state != NULL && *state != NULL) {
        comp->free(*state);
        *state = NULL;
    }
    return OK;
}

size_t instance_serialized_size(void) {
    return sizeof(SavedState);
}

Status instance_serialize(ModelInstance *comp, const void *state, unsigned char *bytes,
                          size_t size, const char *caller) {
    const SavedState *saved = (const SavedState *)state;
    if (!allowed(comp, ANY_MODE, caller)) {
        return Error;
    }
    if (saved == NULL || !state_valid(saved) || bytes == NULL || size < sizeof(SavedState)) {
        logError(comp, "%s: needs a state made by this FMU and %u bytes.", caller,
                 (unsigned)sizeof(SavedState));
        return Error;
    }
    memcpy(bytes, saved, sizeof(SavedState));
    return OK;
}

Status instance_deserialize(ModelInstance *comp, const unsigned char *bytes, size_t size,
                            void **state, const char *caller) {
    SavedState incoming;
    if (!allowed(comp, ANY_MODE, caller)) {
        return Error;
    }
    if (bytes == NULL || state == NULL || size != sizeof(SavedState)) {
        logError(comp, "%s: expected %u bytes of serialized state, got %lu.", caller,
                 (unsigned)sizeof(SavedState), (unsigned long)size);
        return Error;
    }
    memcpy(&incoming, bytes, sizeof(SavedState));
    if (!state_valid(&incoming)) {
        logError(comp, "%s: the bytes are not a serialized state of this FMU.", caller);
        return Error;
    }
    if (*state == NULL) {
        *state = comp->alloc(1, sizeof(SavedState));
        if (*state == NULL) {
            logError(comp, "%s: out of memory.", caller);
            return Error;
        }
    }
    memcpy(*state, &incoming, sizeof(SavedState));
    return OK;
}
