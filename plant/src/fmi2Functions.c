/* FMI 2.0 co-simulation interface of the plant: thin wrappers over cosimulation.c. */
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "model.h"

#ifndef INSTANTIATION_TOKEN
#error "INSTANTIATION_TOKEN (the GUID of modelDescription.xml) must be defined by the build"
#endif

#define COMP ((ModelInstance *)c)
#define MESSAGE_SIZE 2048

/* The FMI 2 logger takes a printf format: pass the message with '%' doubled. */
static void fmi2_log_sink(const ModelInstance *comp, Status status, const char *category,
                          const char *message) {
    const fmi2CallbackFunctions *functions = (const fmi2CallbackFunctions *)comp->environment;
    char escaped[MESSAGE_SIZE];
    size_t i = 0, j = 0;
    if (functions == NULL || functions->logger == NULL) {
        return;
    }
    while (message[i] != '\0' && j + 2 < sizeof(escaped)) {
        if (message[i] == '%') {
            escaped[j++] = '%';
        }
        escaped[j++] = message[i++];
    }
    escaped[j] = '\0';
    functions->logger(functions->componentEnvironment, comp->instanceName, (fmi2Status)status,
                      category, escaped);
}

const char *fmi2GetTypesPlatform(void) {
    return fmi2TypesPlatform;
}

const char *fmi2GetVersion(void) {
    return fmi2Version;
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
    size_t i;
    if (c == NULL) {
        return fmi2Error;
    }
    for (i = 0; i < nCategories; i++) {
        if (categories == NULL || categories[i] == NULL ||
            strcmp(categories[i], "logStatusError") != 0) {
            logError(COMP, "fmi2SetDebugLogging: unknown log category \"%s\"; the only one is "
                           "\"logStatusError\".",
                     categories && categories[i] ? categories[i] : "(null)");
            return fmi2Error;
        }
    }
    COMP->loggingOn = loggingOn ? true : false;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible,
                              fmi2Boolean loggingOn) {
    ModelInstance *comp;
    AllocFn alloc = calloc;
    FreeFn dealloc = free;
    (void)fmuResourceLocation;
    (void)visible;
    if (functions != NULL && functions->allocateMemory != NULL &&
        functions->freeMemory != NULL) {
        alloc = functions->allocateMemory;
        dealloc = functions->freeMemory;
    }
    comp = instance_create(instanceName, fmuGUID, INSTANTIATION_TOKEN, (void *)functions,
                           fmi2_log_sink, alloc, dealloc, loggingOn ? true : false);
    if (comp != NULL && fmuType != fmi2CoSimulation) {
        logError(comp, "fmi2Instantiate: UAVPlant is a co-simulation FMU; model exchange is "
                       "not provided.");
        instance_free(comp);
        return NULL;
    }
    return comp;
}

void fmi2FreeInstance(fmi2Component c) {
    instance_free(COMP);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined,
                               fmi2Real tolerance, fmi2Real startTime,
                               fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    (void)toleranceDefined;
    (void)tolerance;
    (void)stopTimeDefined;
    (void)stopTime;
    if (c == NULL) {
        return fmi2Error;
    }
    if (COMP->mode != ModeInstantiated) {
        logError(COMP, "fmi2SetupExperiment is only allowed before initialization.");
        return fmi2Error;
    }
    COMP->startTime = startTime;
    COMP->time = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    if (c == NULL) {
        return fmi2Error;
    }
    return (fmi2Status)instance_enter_initialization(COMP, COMP->startTime,
                                                     "fmi2EnterInitializationMode");
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    return (fmi2Status)instance_exit_initialization(COMP, "fmi2ExitInitializationMode");
}

fmi2Status fmi2Terminate(fmi2Component c) {
    return (fmi2Status)instance_terminate(COMP, "fmi2Terminate");
}

fmi2Status fmi2Reset(fmi2Component c) {
    return (fmi2Status)instance_reset(COMP);
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[]) {
    return (fmi2Status)instance_get_float64(COMP, vr, nvr, value, "fmi2GetReal");
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
    return (fmi2Status)instance_get_int32(COMP, vr, nvr, value, "fmi2GetInteger");
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[]) {
    size_t i;
    if (c == NULL) {
        return fmi2Error;
    }
    if (nvr > 0 && (vr == NULL || value == NULL)) {
        logError(COMP, "fmi2GetBoolean: the value reference or value array is NULL.");
        return fmi2Error;
    }
    for (i = 0; i < nvr; i++) {
        bool b;
        if (instance_get_boolean(COMP, &vr[i], 1, &b, "fmi2GetBoolean") != OK) {
            return fmi2Error;
        }
        value[i] = b ? fmi2True : fmi2False;
    }
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[]) {
    (void)vr;
    (void)value;
    return (fmi2Status)instance_no_variables(COMP, nvr, "String", "fmi2GetString");
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
    return (fmi2Status)instance_set_float64(COMP, vr, nvr, value, "fmi2SetReal");
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
    return (fmi2Status)instance_set_int32(COMP, vr, nvr, value, "fmi2SetInteger");
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
    size_t i;
    if (c == NULL) {
        return fmi2Error;
    }
    if (nvr > 0 && (vr == NULL || value == NULL)) {
        logError(COMP, "fmi2SetBoolean: the value reference or value array is NULL.");
        return fmi2Error;
    }
    for (i = 0; i < nvr; i++) {
        const bool b = value[i] != fmi2False;
        if (instance_set_boolean(COMP, &vr[i], 1, &b, "fmi2SetBoolean") != OK) {
            return fmi2Error;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[]) {
    (void)vr;
    (void)value;
    return (fmi2Status)instance_no_variables(COMP, nvr, "String", "fmi2SetString");
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    return (fmi2Status)instance_get_state(COMP, FMUstate, "fmi2GetFMUstate");
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
    return (fmi2Status)instance_set_state(COMP, FMUstate, "fmi2SetFMUstate");
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    return (fmi2Status)instance_free_state(COMP, FMUstate);
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size) {
    (void)FMUstate;
    if (c == NULL || size == NULL) {
        return fmi2Error;
    }
    *size = instance_serialized_size();
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate,
                                 fmi2Byte serializedState[], size_t size) {
    return (fmi2Status)instance_serialize(COMP, FMUstate, (unsigned char *)serializedState,
                                          size, "fmi2SerializeFMUstate");
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[],
                                   size_t size, fmi2FMUstate *FMUstate) {
    return (fmi2Status)instance_deserialize(COMP, (const unsigned char *)serializedState, size,
                                            FMUstate, "fmi2DeSerializeFMUstate");
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                        size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[]) {
    (void)vUnknown_ref;
    (void)nUnknown;
    (void)vKnown_ref;
    (void)nKnown;
    (void)dvKnown;
    (void)dvUnknown;
    return (fmi2Status)instance_unsupported(COMP, "fmi2GetDirectionalDerivative",
                                            "providesDirectionalDerivative is false.");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                       size_t nvr, const fmi2Integer order[],
                                       const fmi2Real value[]) {
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return (fmi2Status)instance_unsupported(COMP, "fmi2SetRealInputDerivatives",
                                            "canInterpolateInputs is false.");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                        size_t nvr, const fmi2Integer order[],
                                        fmi2Real value[]) {
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return (fmi2Status)instance_unsupported(COMP, "fmi2GetRealOutputDerivatives",
                                            "maxOutputDerivativeOrder is 0.");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize, fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    (void)noSetFMUStatePriorToCurrentPoint;
    return (fmi2Status)instance_do_step(COMP, currentCommunicationPoint, communicationStepSize,
                                        "fmi2DoStep");
}

fmi2Status fmi2CancelStep(fmi2Component c) {
    return (fmi2Status)instance_unsupported(COMP, "fmi2CancelStep",
                                            "fmi2DoStep never returns fmi2Pending.");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) {
    (void)s;
    (void)value;
    return (fmi2Status)instance_unsupported(COMP, "fmi2GetStatus",
                                            "fmi2DoStep never returns fmi2Pending.");
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value) {
    if (c == NULL || value == NULL) {
        return fmi2Error;
    }
    if (s == fmi2LastSuccessfulTime) {
        *value = COMP->time;
        return fmi2OK;
    }
    return (fmi2Status)instance_unsupported(COMP, "fmi2GetRealStatus",
                                            "only fmi2LastSuccessfulTime is provided.");
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value) {
    (void)s;
    (void)value;
    return (fmi2Status)instance_unsupported(COMP, "fmi2GetIntegerStatus",
                                            "there is no integer status.");
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value) {
    if (c == NULL || value == NULL) {
        return fmi2Error;
    }
    if (s == fmi2Terminated) {
        *value = fmi2False; /* the FMU never asks to stop the simulation */
        return fmi2OK;
    }
    return (fmi2Status)instance_unsupported(COMP, "fmi2GetBooleanStatus",
                                            "only fmi2Terminated is provided.");
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value) {
    (void)s;
    (void)value;
    return (fmi2Status)instance_unsupported(COMP, "fmi2GetStringStatus",
                                            "fmi2DoStep never returns fmi2Pending.");
}
