/* FMI 3.0 co-simulation interface of the plant: thin wrappers over cosimulation.c.
 * Every function of the FMI 3 API is defined (importers bind them all); those this
 * FMU does not provide return fmi3Error with a message saying why.
 */
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"
#include "model.h"

#ifndef INSTANTIATION_TOKEN
#error "INSTANTIATION_TOKEN (the instantiationToken of modelDescription.xml) must be defined"
#endif

#define COMP ((ModelInstance *)instance)

typedef struct {
    fmi3InstanceEnvironment instanceEnvironment;
    fmi3LogMessageCallback logMessage;
} Fmi3Environment;

static void fmi3_log_sink(const ModelInstance *comp, Status status, const char *category,
                          const char *message) {
    const Fmi3Environment *env = (const Fmi3Environment *)comp->environment;
    if (env != NULL && env->logMessage != NULL) {
        env->logMessage(env->instanceEnvironment, (fmi3Status)status, category, message);
    }
}

static bool scalar_counts(ModelInstance *comp, size_t nValueReferences, size_t nValues,
                          const char *caller) {
    if (nValues != nValueReferences) {
        logError(comp, "%s: all variables are scalars, so nValues (%lu) must equal "
                       "nValueReferences (%lu).",
                 caller, (unsigned long)nValues, (unsigned long)nValueReferences);
        return false;
    }
    return true;
}

const char *fmi3GetVersion(void) {
    return fmi3Version;
}

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[]) {
    size_t i;
    if (instance == NULL) {
        return fmi3Error;
    }
    for (i = 0; i < nCategories; i++) {
        if (categories == NULL || categories[i] == NULL ||
            strcmp(categories[i], "logStatusError") != 0) {
            logError(COMP, "fmi3SetDebugLogging: unknown log category \"%s\"; the only one is "
                           "\"logStatusError\".",
                     categories && categories[i] ? categories[i] : "(null)");
            return fmi3Error;
        }
    }
    COMP->loggingOn = loggingOn;
    return fmi3OK;
}

static fmi3Instance instantiate_unsupported(fmi3String instanceName,
                                            fmi3InstanceEnvironment instanceEnvironment,
                                            fmi3LogMessageCallback logMessage,
                                            const char *interfaceName) {
    (void)instanceName;
    if (logMessage != NULL) {
        char message[160];
        strcpy(message, "UAVPlant provides co-simulation only, not ");
        strcat(message, interfaceName);
        strcat(message, ".");
        logMessage(instanceEnvironment, fmi3Error, "logStatusError", message);
    }
    return NULL;
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName,
                                          fmi3String instantiationToken,
                                          fmi3String resourcePath, fmi3Boolean visible,
                                          fmi3Boolean loggingOn,
                                          fmi3InstanceEnvironment instanceEnvironment,
                                          fmi3LogMessageCallback logMessage) {
    (void)instantiationToken;
    (void)resourcePath;
    (void)visible;
    (void)loggingOn;
    return instantiate_unsupported(instanceName, instanceEnvironment, logMessage,
                                   "model exchange");
}

fmi3Instance fmi3InstantiateCoSimulation(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean visible, fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
    fmi3Boolean earlyReturnAllowed, const fmi3ValueReference requiredIntermediateVariables[],
    size_t nRequiredIntermediateVariables, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage, fmi3IntermediateUpdateCallback intermediateUpdate) {
    Fmi3Environment *env;
    ModelInstance *comp;
    (void)resourcePath;
    (void)visible;
    (void)earlyReturnAllowed;
    (void)requiredIntermediateVariables;
    (void)intermediateUpdate;

    env = (Fmi3Environment *)calloc(1, sizeof(Fmi3Environment));
    if (env == NULL) {
        return NULL;
    }
    env->instanceEnvironment = instanceEnvironment;
    env->logMessage = logMessage;
    comp = instance_create(instanceName, instantiationToken, INSTANTIATION_TOKEN, env,
                           fmi3_log_sink, calloc, free, loggingOn);
    if (comp == NULL) {
        free(env);
        return NULL;
    }
    if (eventModeUsed || nRequiredIntermediateVariables > 0) {
        logError(comp, "fmi3InstantiateCoSimulation: %s",
                 eventModeUsed ? "hasEventMode is false, so eventModeUsed must be false."
                               : "providesIntermediateUpdate is false, so no intermediate "
                                 "variables can be required.");
        instance_free(comp);
        free(env);
        return NULL;
    }
    return comp;
}

fmi3Instance fmi3InstantiateScheduledExecution(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean visible, fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage, fmi3ClockUpdateCallback clockUpdate,
    fmi3LockPreemptionCallback lockPreemption, fmi3UnlockPreemptionCallback unlockPreemption) {
    (void)instantiationToken;
    (void)resourcePath;
    (void)visible;
    (void)loggingOn;
    (void)clockUpdate;
    (void)lockPreemption;
    (void)unlockPreemption;
    return instantiate_unsupported(instanceName, instanceEnvironment, logMessage,
                                   "scheduled execution");
}

void fmi3FreeInstance(fmi3Instance instance) {
    void *env;
    if (instance == NULL) {
        return;
    }
    env = COMP->environment;
    instance_free(COMP);
    free(env);
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined,
                                       fmi3Float64 tolerance, fmi3Float64 startTime,
                                       fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
    (void)toleranceDefined;
    (void)tolerance;
    (void)stopTimeDefined;
    (void)stopTime;
    return (fmi3Status)instance_enter_initialization(COMP, startTime,
                                                     "fmi3EnterInitializationMode");
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) {
    return (fmi3Status)instance_exit_initialization(COMP, "fmi3ExitInitializationMode");
}

fmi3Status fmi3EnterEventMode(fmi3Instance instance) {
    return (fmi3Status)instance_unsupported(COMP, "fmi3EnterEventMode", "hasEventMode is false.");
}

fmi3Status fmi3Terminate(fmi3Instance instance) {
    return (fmi3Status)instance_terminate(COMP, "fmi3Terminate");
}

fmi3Status fmi3Reset(fmi3Instance instance) {
    return (fmi3Status)instance_reset(COMP);
}

/* ---- getting and setting values ---- */

fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                          size_t nValueReferences, fmi3Float64 values[], size_t nValues) {
    if (instance == NULL ||
        !scalar_counts(COMP, nValueReferences, nValues, "fmi3GetFloat64")) {
        return fmi3Error;
    }
    return (fmi3Status)instance_get_float64(COMP, valueReferences, nValueReferences, values,
                                            "fmi3GetFloat64");
}

fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                          size_t nValueReferences, const fmi3Float64 values[], size_t nValues) {
    if (instance == NULL ||
        !scalar_counts(COMP, nValueReferences, nValues, "fmi3SetFloat64")) {
        return fmi3Error;
    }
    return (fmi3Status)instance_set_float64(COMP, valueReferences, nValueReferences, values,
                                            "fmi3SetFloat64");
}

fmi3Status fmi3GetBoolean(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                          size_t nValueReferences, fmi3Boolean values[], size_t nValues) {
    if (instance == NULL ||
        !scalar_counts(COMP, nValueReferences, nValues, "fmi3GetBoolean")) {
        return fmi3Error;
    }
    return (fmi3Status)instance_get_boolean(COMP, valueReferences, nValueReferences, values,
                                            "fmi3GetBoolean");
}

fmi3Status fmi3SetBoolean(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                          size_t nValueReferences, const fmi3Boolean values[], size_t nValues) {
    if (instance == NULL ||
        !scalar_counts(COMP, nValueReferences, nValues, "fmi3SetBoolean")) {
        return fmi3Error;
    }
    return (fmi3Status)instance_set_boolean(COMP, valueReferences, nValueReferences, values,
                                            "fmi3SetBoolean");
}

fmi3Status fmi3GetInt32(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                        size_t nValueReferences, fmi3Int32 values[], size_t nValues) {
    if (instance == NULL || !scalar_counts(COMP, nValueReferences, nValues, "fmi3GetInt32")) {
        return fmi3Error;
    }
    return (fmi3Status)instance_get_int32(COMP, valueReferences, nValueReferences, values,
                                          "fmi3GetInt32");
}

fmi3Status fmi3SetInt32(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                        size_t nValueReferences, const fmi3Int32 values[], size_t nValues) {
    if (instance == NULL || !scalar_counts(COMP, nValueReferences, nValues, "fmi3SetInt32")) {
        return fmi3Error;
    }
    return (fmi3Status)instance_set_int32(COMP, valueReferences, nValueReferences, values,
                                          "fmi3SetInt32");
}

/* Types this FMU has no variables of: only empty requests succeed. */
#define NO_VARIABLES(Type, CType)                                                             \
    fmi3Status fmi3Get##Type(fmi3Instance instance, const fmi3ValueReference valueReferences[], \
                             size_t nValueReferences, CType values[], size_t nValues) {      \
        (void)valueReferences;                                                                \
        (void)values;                                                                         \
        (void)nValues;                                                                        \
        return (fmi3Status)instance_no_variables(COMP, nValueReferences, #Type,              \
                                                 "fmi3Get" #Type);                            \
    }                                                                                         \
    fmi3Status fmi3Set##Type(fmi3Instance instance, const fmi3ValueReference valueReferences[], \
                             size_t nValueReferences, const CType values[], size_t nValues) { \
        (void)valueReferences;                                                                \
        (void)values;                                                                         \
        (void)nValues;                                                                        \
        return (fmi3Status)instance_no_variables(COMP, nValueReferences, #Type,              \
                                                 "fmi3Set" #Type);                            \
    }

NO_VARIABLES(Float32, fmi3Float32)
NO_VARIABLES(Int8, fmi3Int8)
NO_VARIABLES(UInt8, fmi3UInt8)
NO_VARIABLES(Int16, fmi3Int16)
NO_VARIABLES(UInt16, fmi3UInt16)
NO_VARIABLES(UInt32, fmi3UInt32)
NO_VARIABLES(Int64, fmi3Int64)
NO_VARIABLES(UInt64, fmi3UInt64)
NO_VARIABLES(String, fmi3String)

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                         size_t nValueReferences, size_t valueSizes[], fmi3Binary values[],
                         size_t nValues) {
    (void)valueReferences;
    (void)valueSizes;
    (void)values;
    (void)nValues;
    return (fmi3Status)instance_no_variables(COMP, nValueReferences, "Binary", "fmi3GetBinary");
}

fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                         size_t nValueReferences, const size_t valueSizes[],
                         const fmi3Binary values[], size_t nValues) {
    (void)valueReferences;
    (void)valueSizes;
    (void)values;
    (void)nValues;
    return (fmi3Status)instance_no_variables(COMP, nValueReferences, "Binary", "fmi3SetBinary");
}

fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                        size_t nValueReferences, fmi3Clock values[]) {
    (void)valueReferences;
    (void)values;
    return (fmi3Status)instance_no_variables(COMP, nValueReferences, "Clock", "fmi3GetClock");
}

fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                        size_t nValueReferences, const fmi3Clock values[]) {
    (void)valueReferences;
    (void)values;
    return (fmi3Status)instance_no_variables(COMP, nValueReferences, "Clock", "fmi3SetClock");
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance,
                                               fmi3ValueReference valueReference,
                                               size_t *nDependencies) {
    (void)valueReference;
    (void)nDependencies;
    return (fmi3Status)instance_unsupported(COMP, "fmi3GetNumberOfVariableDependencies",
                                            "the dependencies are in modelDescription.xml.");
}

fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference dependent,
                                       size_t elementIndicesOfDependent[],
                                       fmi3ValueReference independents[],
                                       size_t elementIndicesOfIndependents[],
                                       fmi3DependencyKind dependencyKinds[],
                                       size_t nDependencies) {
    (void)dependent;
    (void)elementIndicesOfDependent;
    (void)independents;
    (void)elementIndicesOfIndependents;
    (void)dependencyKinds;
    (void)nDependencies;
    return (fmi3Status)instance_unsupported(COMP, "fmi3GetVariableDependencies",
                                            "the dependencies are in modelDescription.xml.");
}

/* ---- FMU state ---- */

fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState *FMUState) {
    return (fmi3Status)instance_get_state(COMP, FMUState, "fmi3GetFMUState");
}

fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState FMUState) {
    return (fmi3Status)instance_set_state(COMP, FMUState, "fmi3SetFMUState");
}

fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState *FMUState) {
    return (fmi3Status)instance_free_state(COMP, FMUState);
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState FMUState,
                                      size_t *size) {
    (void)FMUState;
    if (instance == NULL || size == NULL) {
        return fmi3Error;
    }
    *size = instance_serialized_size();
    return fmi3OK;
}

fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState FMUState,
                                 fmi3Byte serializedState[], size_t size) {
    return (fmi3Status)instance_serialize(COMP, FMUState, serializedState, size,
                                          "fmi3SerializeFMUState");
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte serializedState[],
                                   size_t size, fmi3FMUState *FMUState) {
    return (fmi3Status)instance_deserialize(COMP, serializedState, size, FMUState,
                                            "fmi3DeserializeFMUState");
}

/* ---- not provided: derivatives, configuration, clocks, events, model exchange ---- */

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance,
                                        const fmi3ValueReference unknowns[], size_t nUnknowns,
                                        const fmi3ValueReference knowns[], size_t nKnowns,
                                        const fmi3Float64 seed[], size_t nSeed,
                                        fmi3Float64 sensitivity[], size_t nSensitivity) {
    (void)unknowns;
    (void)nUnknowns;
    (void)knowns;
    (void)nKnowns;
    (void)seed;
    (void)nSeed;
    (void)sensitivity;
    (void)nSensitivity;
    return (fmi3Status)instance_unsupported(COMP, "fmi3GetDirectionalDerivative",
                                            "providesDirectionalDerivatives is false.");
}

fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[],
                                    size_t nUnknowns, const fmi3ValueReference knowns[],
                                    size_t nKnowns, const fmi3Float64 seed[], size_t nSeed,
                                    fmi3Float64 sensitivity[], size_t nSensitivity) {
    (void)unknowns;
    (void)nUnknowns;
    (void)knowns;
    (void)nKnowns;
    (void)seed;
    (void)nSeed;
    (void)sensitivity;
    (void)nSensitivity;
    return (fmi3Status)instance_unsupported(COMP, "fmi3GetAdjointDerivative",
                                            "providesAdjointDerivatives is false.");
}

fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) {
    return (fmi3Status)instance_unsupported(COMP, "fmi3EnterConfigurationMode",
                                            "there are no structural parameters.");
}

fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) {
    return (fmi3Status)instance_unsupported(COMP, "fmi3ExitConfigurationMode",
                                            "there are no structural parameters.");
}

#define NO_CLOCKS(caller) \
    (fmi3Status)instance_unsupported(COMP, caller, "this FMU has no clocks.")

fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance,
                                  const fmi3ValueReference valueReferences[],
                                  size_t nValueReferences, fmi3Float64 intervals[],
                                  fmi3IntervalQualifier qualifiers[]) {
    (void)valueReferences;
    (void)nValueReferences;
    (void)intervals;
    (void)qualifiers;
    return NO_CLOCKS("fmi3GetIntervalDecimal");
}

fmi3Status fmi3GetIntervalFraction(fmi3Instance instance,
                                   const fmi3ValueReference valueReferences[],
                                   size_t nValueReferences, fmi3UInt64 counters[],
                                   fmi3UInt64 resolutions[],
                                   fmi3IntervalQualifier qualifiers[]) {
    (void)valueReferences;
    (void)nValueReferences;
    (void)counters;
    (void)resolutions;
    (void)qualifiers;
    return NO_CLOCKS("fmi3GetIntervalFraction");
}

fmi3Status fmi3GetShiftDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                               size_t nValueReferences, fmi3Float64 shifts[]) {
    (void)valueReferences;
    (void)nValueReferences;
    (void)shifts;
    return NO_CLOCKS("fmi3GetShiftDecimal");
}

fmi3Status fmi3GetShiftFraction(fmi3Instance instance,
                                const fmi3ValueReference valueReferences[],
                                size_t nValueReferences, fmi3UInt64 counters[],
                                fmi3UInt64 resolutions[]) {
    (void)valueReferences;
    (void)nValueReferences;
    (void)counters;
    (void)resolutions;
    return NO_CLOCKS("fmi3GetShiftFraction");
}

fmi3Status fmi3SetIntervalDecimal(fmi3Instance instance,
                                  const fmi3ValueReference valueReferences[],
                                  size_t nValueReferences, const fmi3Float64 intervals[]) {
    (void)valueReferences;
    (void)nValueReferences;
    (void)intervals;
    return NO_CLOCKS("fmi3SetIntervalDecimal");
}

fmi3Status fmi3SetIntervalFraction(fmi3Instance instance,
                                   const fmi3ValueReference valueReferences[],
                                   size_t nValueReferences, const fmi3UInt64 counters[],
                                   const fmi3UInt64 resolutions[]) {
    (void)valueReferences;
    (void)nValueReferences;
    (void)counters;
    (void)resolutions;
    return NO_CLOCKS("fmi3SetIntervalFraction");
}

fmi3Status fmi3SetShiftDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                               size_t nValueReferences, const fmi3Float64 shifts[]) {
    (void)valueReferences;
    (void)nValueReferences;
    (void)shifts;
    return NO_CLOCKS("fmi3SetShiftDecimal");
}

fmi3Status fmi3SetShiftFraction(fmi3Instance instance,
                                const fmi3ValueReference valueReferences[],
                                size_t nValueReferences, const fmi3UInt64 counters[],
                                const fmi3UInt64 resolutions[]) {
    (void)valueReferences;
    (void)nValueReferences;
    (void)counters;
    (void)resolutions;
    return NO_CLOCKS("fmi3SetShiftFraction");
}

fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance) {
    return (fmi3Status)instance_unsupported(COMP, "fmi3EvaluateDiscreteStates",
                                            "there are no discrete states.");
}

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean *discreteStatesNeedUpdate,
                                    fmi3Boolean *terminateSimulation,
                                    fmi3Boolean *nominalsOfContinuousStatesChanged,
                                    fmi3Boolean *valuesOfContinuousStatesChanged,
                                    fmi3Boolean *nextEventTimeDefined,
                                    fmi3Float64 *nextEventTime) {
    (void)discreteStatesNeedUpdate;
    (void)terminateSimulation;
    (void)nominalsOfContinuousStatesChanged;
    (void)valuesOfContinuousStatesChanged;
    (void)nextEventTimeDefined;
    (void)nextEventTime;
    return (fmi3Status)instance_unsupported(COMP, "fmi3UpdateDiscreteStates",
                                            "hasEventMode is false.");
}

#define NOT_ME(caller) \
    (fmi3Status)instance_unsupported(COMP, caller, "it belongs to model exchange.")

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance) {
    return NOT_ME("fmi3EnterContinuousTimeMode");
}

fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance,
                                       fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi3Boolean *enterEventMode,
                                       fmi3Boolean *terminateSimulation) {
    (void)noSetFMUStatePriorToCurrentPoint;
    (void)enterEventMode;
    (void)terminateSimulation;
    return NOT_ME("fmi3CompletedIntegratorStep");
}

fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64 time) {
    (void)time;
    return NOT_ME("fmi3SetTime");
}

fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64 continuousStates[],
                                   size_t nContinuousStates) {
    (void)continuousStates;
    (void)nContinuousStates;
    return NOT_ME("fmi3SetContinuousStates");
}

fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance, fmi3Float64 derivatives[],
                                             size_t nContinuousStates) {
    (void)derivatives;
    (void)nContinuousStates;
    return NOT_ME("fmi3GetContinuousStateDerivatives");
}

fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64 eventIndicators[],
                                  size_t nEventIndicators) {
    (void)eventIndicators;
    (void)nEventIndicators;
    return NOT_ME("fmi3GetEventIndicators");
}

fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64 continuousStates[],
                                   size_t nContinuousStates) {
    (void)continuousStates;
    (void)nContinuousStates;
    return NOT_ME("fmi3GetContinuousStates");
}

fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance, fmi3Float64 nominals[],
                                             size_t nContinuousStates) {
    (void)nominals;
    (void)nContinuousStates;
    return NOT_ME("fmi3GetNominalsOfContinuousStates");
}

fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t *nEventIndicators) {
    (void)nEventIndicators;
    return NOT_ME("fmi3GetNumberOfEventIndicators");
}

fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t *nContinuousStates) {
    (void)nContinuousStates;
    return NOT_ME("fmi3GetNumberOfContinuousStates");
}

/* ---- co-simulation ---- */

fmi3Status fmi3EnterStepMode(fmi3Instance instance) {
    return (fmi3Status)instance_unsupported(
        COMP, "fmi3EnterStepMode",
        "hasEventMode is false: fmi3ExitInitializationMode enters step mode directly.");
}

fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance,
                                    const fmi3ValueReference valueReferences[],
                                    size_t nValueReferences, const fmi3Int32 orders[],
                                    fmi3Float64 values[], size_t nValues) {
    (void)valueReferences;
    (void)nValueReferences;
    (void)orders;
    (void)values;
    (void)nValues;
    return (fmi3Status)instance_unsupported(COMP, "fmi3GetOutputDerivatives",
                                            "maxOutputDerivativeOrder is 0.");
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint,
                      fmi3Float64 communicationStepSize,
                      fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                      fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminateSimulation,
                      fmi3Boolean *earlyReturn, fmi3Float64 *lastSuccessfulTime) {
    Status status;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (instance == NULL) {
        return fmi3Error;
    }
    status = instance_do_step(COMP, currentCommunicationPoint, communicationStepSize,
                              "fmi3DoStep");
    if (eventHandlingNeeded != NULL) *eventHandlingNeeded = fmi3False;
    if (terminateSimulation != NULL) *terminateSimulation = fmi3False;
    if (earlyReturn != NULL) *earlyReturn = fmi3False;
    if (lastSuccessfulTime != NULL) *lastSuccessfulTime = COMP->time;
    return (fmi3Status)status;
}

fmi3Status fmi3ActivateModelPartition(fmi3Instance instance, fmi3ValueReference clockReference,
                                      fmi3Float64 activationTime) {
    (void)clockReference;
    (void)activationTime;
    return (fmi3Status)instance_unsupported(COMP, "fmi3ActivateModelPartition",
                                            "it belongs to scheduled execution.");
}
