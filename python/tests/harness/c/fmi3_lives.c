/* fmi3_lives: drives one FMI 3.0 Co-Simulation shared library through whole lives, for a memory
 * checker to watch (python/tests/test_memcheck.py runs it under valgrind memcheck), as fmi2_lives
 * does through FMI 2.0.
 *
 *   fmi3_lives LIBRARY TOKEN RESOURCE_PATH LIVES STEPS STEP_S [VR... | bVR=0|1 ...]
 *
 * A life: instantiate, debug logging on, initialisation, STEPS steps of STEP_S reading the
 * Float64 value references VR..., the FMU state got, measured, serialized, deserialized, set back
 * and freed, one refused call (a negative step, fmi3Error), reset, the Booleans bVR=0|1 set,
 * initialisation again, steps, terminate, free. Every status is checked; the exit code is 0 only
 * if each call answered as the standard says. The types are those of the FMI 3.0 headers
 * (fmi3PlatformTypes.h, fmi3FunctionTypes.h), declared here so the harness needs no other file. */
#include <dlfcn.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi3Instance;
typedef void *fmi3InstanceEnvironment;
typedef void *fmi3FMUState;
typedef uint32_t fmi3ValueReference;
typedef double fmi3Float64;
typedef bool fmi3Boolean;
typedef uint8_t fmi3Byte;
typedef const char *fmi3String;
typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;

typedef void (*LogMessage)(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);
typedef fmi3Instance (*Instantiate)(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean,
                                    fmi3Boolean, fmi3Boolean, const fmi3ValueReference[], size_t,
                                    fmi3InstanceEnvironment, LogMessage, void *);
typedef fmi3Status (*SetDebugLogging)(fmi3Instance, fmi3Boolean, size_t, const fmi3String[]);
typedef fmi3Status (*EnterInit)(fmi3Instance, fmi3Boolean, fmi3Float64, fmi3Float64, fmi3Boolean,
                                fmi3Float64);
typedef fmi3Status (*Call)(fmi3Instance);
typedef void (*FreeInstance)(fmi3Instance);
typedef fmi3Status (*DoStep)(fmi3Instance, fmi3Float64, fmi3Float64, fmi3Boolean, fmi3Boolean *,
                             fmi3Boolean *, fmi3Boolean *, fmi3Float64 *);
typedef fmi3Status (*GetFloat64)(fmi3Instance, const fmi3ValueReference[], size_t, fmi3Float64[],
                                 size_t);
typedef fmi3Status (*SetBoolean)(fmi3Instance, const fmi3ValueReference[], size_t,
                                 const fmi3Boolean[], size_t);
typedef fmi3Status (*GetFMUState)(fmi3Instance, fmi3FMUState *);
typedef fmi3Status (*SetFMUState)(fmi3Instance, fmi3FMUState);
typedef fmi3Status (*SerializedSize)(fmi3Instance, fmi3FMUState, size_t *);
typedef fmi3Status (*Serialize)(fmi3Instance, fmi3FMUState, fmi3Byte[], size_t);
typedef fmi3Status (*Deserialize)(fmi3Instance, const fmi3Byte[], size_t, fmi3FMUState *);

static int failures = 0;

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                   fmi3String message) {
    (void)env;
    printf("[%d %s] %s\n", (int)status, category ? category : "?", message ? message : "(null)");
}

static void *symbol(void *lib, const char *name) {
    void *f = dlsym(lib, name);
    if (!f) {
        fprintf(stderr, "fmi3_lives: %s missing\n", name);
        exit(2);
    }
    return f;
}

static void expect(const char *what, fmi3Status got, fmi3Status want) {
    if (got != want) {
        fprintf(stderr, "fmi3_lives: %s returned %d, expected %d\n", what, (int)got, (int)want);
        failures++;
    }
}

int main(int argc, char **argv) {
    if (argc < 7) {
        fprintf(stderr,
                "usage: fmi3_lives LIBRARY TOKEN RESOURCE_PATH LIVES STEPS STEP_S [VR | bVR=0|1]...\n");
        return 2;
    }
    const char *token = argv[2], *resources = argv[3];
    int lives = atoi(argv[4]), steps = atoi(argv[5]);
    double h = atof(argv[6]);
    size_t n = (size_t)(argc - 7), nvr = 0, nb = 0;
    fmi3ValueReference *vr = calloc(n ? n : 1, sizeof *vr), *bvr = calloc(n ? n : 1, sizeof *bvr);
    fmi3Float64 *values = calloc(n ? n : 1, sizeof *values);
    fmi3Boolean *bvalues = calloc(n ? n : 1, sizeof *bvalues);
    for (size_t i = 0; i < n; i++) {
        const char *a = argv[7 + i];
        if (a[0] == 'b') { /* bVR=0|1: a Boolean set after fmi3Reset */
            char *eq;
            bvr[nb] = (fmi3ValueReference)strtoul(a + 1, &eq, 10);
            bvalues[nb++] = (*eq == '=' && eq[1] == '1');
        } else {
            vr[nvr++] = (fmi3ValueReference)strtoul(a, NULL, 10);
        }
    }

    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "fmi3_lives: %s\n", dlerror());
        return 2;
    }
    Instantiate instantiate = (Instantiate)symbol(lib, "fmi3InstantiateCoSimulation");
    SetDebugLogging set_debug_logging = (SetDebugLogging)symbol(lib, "fmi3SetDebugLogging");
    EnterInit enter_init = (EnterInit)symbol(lib, "fmi3EnterInitializationMode");
    Call exit_init = (Call)symbol(lib, "fmi3ExitInitializationMode");
    Call terminate = (Call)symbol(lib, "fmi3Terminate");
    Call reset = (Call)symbol(lib, "fmi3Reset");
    FreeInstance free_instance = (FreeInstance)symbol(lib, "fmi3FreeInstance");
    DoStep do_step = (DoStep)symbol(lib, "fmi3DoStep");
    GetFloat64 get_float64 = (GetFloat64)symbol(lib, "fmi3GetFloat64");
    SetBoolean set_boolean = (SetBoolean)symbol(lib, "fmi3SetBoolean");
    GetFMUState get_state = (GetFMUState)symbol(lib, "fmi3GetFMUState");
    SetFMUState set_state = (SetFMUState)symbol(lib, "fmi3SetFMUState");
    GetFMUState free_state = (GetFMUState)symbol(lib, "fmi3FreeFMUState");
    SerializedSize serialized_size = (SerializedSize)symbol(lib, "fmi3SerializedFMUStateSize");
    Serialize serialize = (Serialize)symbol(lib, "fmi3SerializeFMUState");
    Deserialize deserialize = (Deserialize)symbol(lib, "fmi3DeserializeFMUState");

    for (int life = 0; life < lives; life++) {
        fmi3Instance c = instantiate("memcheck", token, resources, false, true, false, false, NULL,
                                     0, NULL, logger, NULL);
        if (!c) {
            fprintf(stderr, "fmi3_lives: fmi3InstantiateCoSimulation returned NULL\n");
            return 1;
        }
        expect("fmi3SetDebugLogging", set_debug_logging(c, true, 0, NULL), fmi3OK);
        double t = 0.0;
        fmi3Boolean event, stop, early;
        fmi3Float64 last;
        for (int round = 0; round < 2; round++) {
            expect("fmi3EnterInitializationMode", enter_init(c, false, 0.0, 0.0, false, 0.0),
                   fmi3OK);
            expect("fmi3ExitInitializationMode", exit_init(c), fmi3OK);
            t = 0.0;
            for (int i = 0; i < steps; i++, t += h) {
                expect("fmi3DoStep", do_step(c, t, h, false, &event, &stop, &early, &last),
                       fmi3OK);
                if (nvr) expect("fmi3GetFloat64", get_float64(c, vr, nvr, values, nvr), fmi3OK);
            }
            if (round == 1) break;
            /* The FMU state: get, serialize, deserialize, set back, free both copies. */
            fmi3FMUState state = NULL, copy = NULL;
            size_t size = 0;
            expect("fmi3GetFMUState", get_state(c, &state), fmi3OK);
            expect("fmi3SerializedFMUStateSize", serialized_size(c, state, &size), fmi3OK);
            fmi3Byte *bytes = malloc(size ? size : 1);
            expect("fmi3SerializeFMUState", serialize(c, state, bytes, size), fmi3OK);
            expect("fmi3DeserializeFMUState", deserialize(c, bytes, size, &copy), fmi3OK);
            expect("fmi3DoStep", do_step(c, t, h, false, &event, &stop, &early, &last), fmi3OK);
            expect("fmi3SetFMUState", set_state(c, copy), fmi3OK);
            expect("fmi3FreeFMUState", free_state(c, &state), fmi3OK);
            expect("fmi3FreeFMUState", free_state(c, &copy), fmi3OK);
            free(bytes);
            /* A refused call (the error path must not leak either), then reset. */
            expect("fmi3DoStep (negative step)",
                   do_step(c, t, -h, false, &event, &stop, &early, &last), fmi3Error);
            expect("fmi3Reset", reset(c), fmi3OK);
            if (nb) expect("fmi3SetBoolean", set_boolean(c, bvr, nb, bvalues, nb), fmi3OK);
        }
        expect("fmi3Terminate", terminate(c), fmi3OK);
        free_instance(c);
    }
    free(vr);
    free(bvr);
    free(values);
    free(bvalues);
    dlclose(lib);
    printf("fmi3_lives: %d lives, %d failures\n", lives, failures);
    return failures ? 1 : 0;
}
