/* lives.h: the body of fmi2_lives.c and fmi3_lives.c, one program for either FMI version
 * (FMI_VERSION 2 or 3, defined by the file that includes it): what differs between the two APIs
 * (the types, the logger, instantiation, initialisation, the step, the typed get / set) is
 * written once per version below, the lives themselves once for both.
 *
 *   fmiN_lives LIBRARY GUID|TOKEN RESOURCE_URI|RESOURCE_PATH LIVES STEPS STEP_S [VR | bVR=0|1]...
 *
 * A life: instantiate, debug logging on, initialisation, STEPS steps of STEP_S reading the
 * Real (Float64) value references VR..., the FMU state got, measured, serialized, deserialized,
 * set back and freed, one refused call (a negative step, fmiNError), reset, the Booleans bVR=0|1
 * set, initialisation again, steps, terminate, free. Every status is checked; the exit code is 0
 * only if each call answered as the standard says. The types are those of the FMI headers,
 * declared here so the harness needs no other file. */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void *symbol(void *lib, const char *name);
static void expect(const char *what, int got, int want);

#if FMI_VERSION == 2
#define LIVES "fmi2_lives"
#define USAGE "LIBRARY GUID RESOURCE_URI"
/* The FMI 2.0 name of a function (FN(GetFMUstate, GetFMUState): "fmi2GetFMUstate"). */
#define FN(two, three) "fmi2" #two

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef char fmi2Byte;
typedef const char *fmi2String;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;

typedef struct {
    void (*logger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component Instance;
typedef fmi2FMUstate FMUState;
typedef fmi2ValueReference ValueReference;
typedef fmi2Real Real;
typedef fmi2Boolean Boolean;
typedef fmi2Byte Byte;
typedef fmi2String String;
typedef fmi2Status Status;
#define OK fmi2OK
#define ERROR fmi2Error

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    va_list args;
    va_start(args, message);
    printf("[%s %d %s] ", name ? name : "?", (int)status, category ? category : "?");
    vprintf(message ? message : "(null)", args);
    printf("\n");
    va_end(args);
}

static fmi2Component (*instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                    const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
static fmi2Status (*setup)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
static fmi2Status (*enter_init)(fmi2Component);
static fmi2Status (*do_step)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
static fmi2Status (*get_real)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Real[]);
static fmi2Status (*set_boolean)(fmi2Component, const fmi2ValueReference[], size_t,
                                 const fmi2Boolean[]);
static fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

static void load_version(void *lib) {
    *(void **)&instantiate = symbol(lib, "fmi2Instantiate");
    *(void **)&setup = symbol(lib, "fmi2SetupExperiment");
    *(void **)&enter_init = symbol(lib, "fmi2EnterInitializationMode");
    *(void **)&do_step = symbol(lib, "fmi2DoStep");
    *(void **)&get_real = symbol(lib, "fmi2GetReal");
    *(void **)&set_boolean = symbol(lib, "fmi2SetBoolean");
}

static Instance new_instance(const char *guid, const char *resources) {
    return instantiate("memcheck", fmi2CoSimulation, guid, resources, &callbacks, 0, 1);
}

/* fmi2SetupExperiment and fmi2EnterInitializationMode (fmi2ExitInitializationMode follows). */
static void enter_initialization(Instance c) {
    expect("fmi2SetupExperiment", setup(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    expect("fmi2EnterInitializationMode", enter_init(c), fmi2OK);
}

static Status step(Instance c, double t, double h) { return do_step(c, t, h, 0); }

static Status get_reals(Instance c, const ValueReference vr[], size_t n, Real values[]) {
    return get_real(c, vr, n, values);
}

static Status set_booleans(Instance c, const ValueReference vr[], size_t n,
                           const Boolean values[]) {
    return set_boolean(c, vr, n, values);
}

#elif FMI_VERSION == 3
#define LIVES "fmi3_lives"
#define USAGE "LIBRARY TOKEN RESOURCE_PATH"
/* The FMI 3.0 name of a function (FN(GetFMUstate, GetFMUState): "fmi3GetFMUState"). */
#define FN(two, three) "fmi3" #three

typedef void *fmi3Instance;
typedef void *fmi3InstanceEnvironment;
typedef void *fmi3FMUState;
typedef uint32_t fmi3ValueReference;
typedef double fmi3Float64;
typedef bool fmi3Boolean;
typedef uint8_t fmi3Byte;
typedef const char *fmi3String;
typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;

typedef fmi3Instance Instance;
typedef fmi3FMUState FMUState;
typedef fmi3ValueReference ValueReference;
typedef fmi3Float64 Real;
typedef fmi3Boolean Boolean;
typedef fmi3Byte Byte;
typedef fmi3String String;
typedef fmi3Status Status;
#define OK fmi3OK
#define ERROR fmi3Error

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                   fmi3String message) {
    (void)env;
    printf("[%d %s] %s\n", (int)status, category ? category : "?", message ? message : "(null)");
}

typedef void (*LogMessage)(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);
static fmi3Instance (*instantiate)(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean,
                                   fmi3Boolean, fmi3Boolean, const fmi3ValueReference[], size_t,
                                   fmi3InstanceEnvironment, LogMessage, void *);
static fmi3Status (*enter_init)(fmi3Instance, fmi3Boolean, fmi3Float64, fmi3Float64, fmi3Boolean,
                                fmi3Float64);
static fmi3Status (*do_step)(fmi3Instance, fmi3Float64, fmi3Float64, fmi3Boolean, fmi3Boolean *,
                             fmi3Boolean *, fmi3Boolean *, fmi3Float64 *);
static fmi3Status (*get_float64)(fmi3Instance, const fmi3ValueReference[], size_t,
                                 fmi3Float64[], size_t);
static fmi3Status (*set_boolean)(fmi3Instance, const fmi3ValueReference[], size_t,
                                 const fmi3Boolean[], size_t);

static void load_version(void *lib) {
    *(void **)&instantiate = symbol(lib, "fmi3InstantiateCoSimulation");
    *(void **)&enter_init = symbol(lib, "fmi3EnterInitializationMode");
    *(void **)&do_step = symbol(lib, "fmi3DoStep");
    *(void **)&get_float64 = symbol(lib, "fmi3GetFloat64");
    *(void **)&set_boolean = symbol(lib, "fmi3SetBoolean");
}

static Instance new_instance(const char *token, const char *resources) {
    return instantiate("memcheck", token, resources, false, true, false, false, NULL, 0, NULL,
                       logger, NULL);
}

/* fmi3EnterInitializationMode (fmi3ExitInitializationMode follows). */
static void enter_initialization(Instance c) {
    expect("fmi3EnterInitializationMode", enter_init(c, false, 0.0, 0.0, false, 0.0), fmi3OK);
}

static Status step(Instance c, double t, double h) {
    fmi3Boolean event, stop, early;
    fmi3Float64 last;
    return do_step(c, t, h, false, &event, &stop, &early, &last);
}

static Status get_reals(Instance c, const ValueReference vr[], size_t n, Real values[]) {
    return get_float64(c, vr, n, values, n);
}

static Status set_booleans(Instance c, const ValueReference vr[], size_t n,
                           const Boolean values[]) {
    return set_boolean(c, vr, n, values, n);
}

#else
#error "define FMI_VERSION as 2 or 3 before including lives.h"
#endif

/* The functions alike in both versions (the same arguments, the names of FN). */
typedef Status (*Call)(Instance);
typedef Status (*SetDebugLogging)(Instance, Boolean, size_t, const String[]);
typedef void (*FreeInstance)(Instance);
typedef Status (*GetFMUState)(Instance, FMUState *);
typedef Status (*SetFMUState)(Instance, FMUState);
typedef Status (*SerializedSize)(Instance, FMUState, size_t *);
typedef Status (*Serialize)(Instance, FMUState, Byte[], size_t);
typedef Status (*Deserialize)(Instance, const Byte[], size_t, FMUState *);

static int failures = 0;

static void *symbol(void *lib, const char *name) {
    void *f = dlsym(lib, name);
    if (!f) {
        fprintf(stderr, LIVES ": %s missing\n", name);
        exit(2);
    }
    return f;
}

static void expect(const char *what, int got, int want) {
    if (got != want) {
        fprintf(stderr, LIVES ": %s returned %d, expected %d\n", what, got, want);
        failures++;
    }
}

int main(int argc, char **argv) {
    if (argc < 7) {
        fprintf(stderr, "usage: " LIVES " " USAGE " LIVES STEPS STEP_S [VR | bVR=0|1]...\n");
        return 2;
    }
    const char *token = argv[2], *resources = argv[3];
    int lives = atoi(argv[4]), steps = atoi(argv[5]);
    double h = atof(argv[6]);
    size_t n = (size_t)(argc - 7), nvr = 0, nb = 0;
    ValueReference *vr = calloc(n ? n : 1, sizeof *vr), *bvr = calloc(n ? n : 1, sizeof *bvr);
    Real *values = calloc(n ? n : 1, sizeof *values);
    Boolean *bvalues = calloc(n ? n : 1, sizeof *bvalues);
    for (size_t i = 0; i < n; i++) {
        const char *a = argv[7 + i];
        if (a[0] == 'b') { /* bVR=0|1: a Boolean set after the reset */
            char *eq;
            bvr[nb] = (ValueReference)strtoul(a + 1, &eq, 10);
            bvalues[nb++] = (*eq == '=' && eq[1] == '1');
        } else {
            vr[nvr++] = (ValueReference)strtoul(a, NULL, 10);
        }
    }

    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, LIVES ": %s\n", dlerror());
        return 2;
    }
    load_version(lib);
    SetDebugLogging set_debug_logging =
        (SetDebugLogging)symbol(lib, FN(SetDebugLogging, SetDebugLogging));
    Call exit_init = (Call)symbol(lib, FN(ExitInitializationMode, ExitInitializationMode));
    Call terminate = (Call)symbol(lib, FN(Terminate, Terminate));
    Call reset = (Call)symbol(lib, FN(Reset, Reset));
    FreeInstance free_instance = (FreeInstance)symbol(lib, FN(FreeInstance, FreeInstance));
    GetFMUState get_state = (GetFMUState)symbol(lib, FN(GetFMUstate, GetFMUState));
    SetFMUState set_state = (SetFMUState)symbol(lib, FN(SetFMUstate, SetFMUState));
    GetFMUState free_state = (GetFMUState)symbol(lib, FN(FreeFMUstate, FreeFMUState));
    SerializedSize serialized_size =
        (SerializedSize)symbol(lib, FN(SerializedFMUstateSize, SerializedFMUStateSize));
    Serialize serialize = (Serialize)symbol(lib, FN(SerializeFMUstate, SerializeFMUState));
    Deserialize deserialize =
        (Deserialize)symbol(lib, FN(DeSerializeFMUstate, DeserializeFMUState));

    for (int life = 0; life < lives; life++) {
        Instance c = new_instance(token, resources);
        if (!c) {
            fprintf(stderr, LIVES ": %s returned NULL\n",
                    FN(Instantiate, InstantiateCoSimulation));
            return 1;
        }
        expect(FN(SetDebugLogging, SetDebugLogging), set_debug_logging(c, 1, 0, NULL), OK);
        double t = 0.0;
        for (int round = 0; round < 2; round++) {
            enter_initialization(c);
            expect(FN(ExitInitializationMode, ExitInitializationMode), exit_init(c), OK);
            t = 0.0;
            for (int i = 0; i < steps; i++, t += h) {
                expect(FN(DoStep, DoStep), step(c, t, h), OK);
                if (nvr) expect(FN(GetReal, GetFloat64), get_reals(c, vr, nvr, values), OK);
            }
            if (round == 1) break;
            /* The FMU state: get, serialize, deserialize, set back, free both copies. */
            FMUState state = NULL, copy = NULL;
            size_t size = 0;
            expect(FN(GetFMUstate, GetFMUState), get_state(c, &state), OK);
            expect(FN(SerializedFMUstateSize, SerializedFMUStateSize),
                   serialized_size(c, state, &size), OK);
            Byte *bytes = malloc(size ? size : 1);
            expect(FN(SerializeFMUstate, SerializeFMUState), serialize(c, state, bytes, size), OK);
            expect(FN(DeSerializeFMUstate, DeserializeFMUState), deserialize(c, bytes, size, &copy),
                   OK);
            expect(FN(DoStep, DoStep), step(c, t, h), OK);
            expect(FN(SetFMUstate, SetFMUState), set_state(c, copy), OK);
            expect(FN(FreeFMUstate, FreeFMUState), free_state(c, &state), OK);
            expect(FN(FreeFMUstate, FreeFMUState), free_state(c, &copy), OK);
            free(bytes);
            /* A refused call (the error path must not leak either), then reset. */
            expect(FN(DoStep, DoStep) " (negative step)", step(c, t, -h), ERROR);
            expect(FN(Reset, Reset), reset(c), OK);
            if (nb) expect(FN(SetBoolean, SetBoolean), set_booleans(c, bvr, nb, bvalues), OK);
        }
        expect(FN(Terminate, Terminate), terminate(c), OK);
        free_instance(c);
    }
    free(vr);
    free(bvr);
    free(values);
    free(bvalues);
    dlclose(lib);
    printf(LIVES ": %d lives, %d failures\n", lives, failures);
    return failures ? 1 : 0;
}
