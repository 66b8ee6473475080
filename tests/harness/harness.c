/*
 * A small FMI 2.0 master in C, built for each platform of the FMU (tests/python/test_platforms.py
 * builds and runs it: natively, under qemu-aarch64 and under Wine). It prints what the Rust C-ABI
 * suite checks first (tests/c_abi.rs): instantiate with resources, a run, an FMU state round trip
 * through its bytes, and the log, so that the platforms' outputs can be compared line for line.
 * Every Real is printed as its 64 bits in hex: "the same result" means the same bits.
 *
 *   harness LIBRARY GUID RESOURCE_URI STEPS STEP_SIZE BAD_INPUT_VR [set:VR=VALUE...] OUTPUT_VR...
 *
 * Each set:VR=VALUE is an fmi2SetReal before initialization (a start value or an input).
 *
 * Exit status 0 when every call returned what FMI 2.0 says it must, 1 otherwise (with a line
 * that says which).
 */
#include <inttypes.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
#define LOAD(path) ((void *)LoadLibraryA(path))
#define LOAD_ERROR() "LoadLibrary failed"
#define SYMBOL(lib, name) ((void *)GetProcAddress((HMODULE)(lib), name))
#else
#include <dlfcn.h>
#define LOAD(path) dlopen(path, RTLD_NOW | RTLD_LOCAL)
#define LOAD_ERROR() dlerror()
#define SYMBOL(lib, name) dlsym(lib, name)
#endif

/* The fmi2 types this master uses (fmi2TypesPlatform.h, fmi2FunctionTypes.h). */
typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef char fmi2Byte;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef void (*fmi2Logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
typedef struct {
    fmi2Logger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

typedef const char *(*GetString)(void);
typedef fmi2Component (*Instantiate)(const char *, fmi2Type, const char *, const char *,
                                     const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef void (*FreeInstance)(fmi2Component);
typedef fmi2Status (*SetDebugLogging)(fmi2Component, fmi2Boolean, size_t, const char *const[]);
typedef fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
typedef fmi2Status (*Component)(fmi2Component);
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef fmi2Status (*RealAccess)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Real[]);
typedef fmi2Status (*StateAccess)(fmi2Component, fmi2FMUstate *);
typedef fmi2Status (*SetState)(fmi2Component, fmi2FMUstate);
typedef fmi2Status (*StateSize)(fmi2Component, fmi2FMUstate, size_t *);
typedef fmi2Status (*Serialize)(fmi2Component, fmi2FMUstate, fmi2Byte[], size_t);
typedef fmi2Status (*Deserialize)(fmi2Component, const fmi2Byte[], size_t, fmi2FMUstate *);

static int failures = 0;

static void logger(void *env, const char *instance, fmi2Status status, const char *category,
                   const char *message, ...) {
    /* Large enough for a cloud's fmi2GetReal log line: a cut line would compare as different. */
    static char text[1 << 20];
    va_list args;
    (void)env;
    va_start(args, message);
    vsnprintf(text, sizeof text, message, args);
    va_end(args);
    printf("log %s status=%d %s: %s\n", instance ? instance : "(null)", (int)status, category, text);
}

static void *symbol(void *lib, const char *name) {
    void *f = SYMBOL(lib, name);
    if (!f) {
        printf("FAIL: the library exports no %s\n", name);
        exit(1);
    }
    return f;
}

static void expect(fmi2Status got, fmi2Status want, const char *call) {
    if (got != want) {
        printf("FAIL: %s returned %d, wanted %d\n", call, (int)got, (int)want);
        failures++;
    }
}

static uint64_t bits(double x) {
    uint64_t b;
    memcpy(&b, &x, sizeof b);
    return b;
}

int main(int argc, char **argv) {
    if (argc < 8) {
        fprintf(stderr, "usage: harness LIBRARY GUID RESOURCE_URI STEPS STEP_SIZE BAD_INPUT_VR [set:VR=VALUE...] OUTPUT_VR...\n");
        return 2;
    }
    const char *guid = argv[2], *resources = argv[3];
    int steps = atoi(argv[4]);
    double h = atof(argv[5]);
    fmi2ValueReference bad_input = (fmi2ValueReference)strtoul(argv[6], NULL, 10);
    int first_output = 7;
    while (first_output < argc && strncmp(argv[first_output], "set:", 4) == 0) first_output++;
    size_t n = (size_t)(argc - first_output);
    fmi2ValueReference *vr = malloc(n * sizeof *vr);
    fmi2Real *values = malloc(n * sizeof *values);
    uint64_t *after = calloc(n * (size_t)steps, sizeof *after);
    for (size_t i = 0; i < n; i++) vr[i] = (fmi2ValueReference)strtoul(argv[first_output + i], NULL, 10);

    void *lib = LOAD(argv[1]);
    if (!lib) {
        printf("FAIL: cannot load %s: %s\n", argv[1], LOAD_ERROR());
        return 1;
    }
    GetString types = (GetString)symbol(lib, "fmi2GetTypesPlatform");
    GetString version = (GetString)symbol(lib, "fmi2GetVersion");
    Instantiate instantiate = (Instantiate)symbol(lib, "fmi2Instantiate");
    FreeInstance free_instance = (FreeInstance)symbol(lib, "fmi2FreeInstance");
    SetDebugLogging set_logging = (SetDebugLogging)symbol(lib, "fmi2SetDebugLogging");
    SetupExperiment setup = (SetupExperiment)symbol(lib, "fmi2SetupExperiment");
    Component enter_init = (Component)symbol(lib, "fmi2EnterInitializationMode");
    Component exit_init = (Component)symbol(lib, "fmi2ExitInitializationMode");
    Component terminate = (Component)symbol(lib, "fmi2Terminate");
    DoStep do_step = (DoStep)symbol(lib, "fmi2DoStep");
    RealAccess get_real = (RealAccess)symbol(lib, "fmi2GetReal");
    RealAccess set_real = (RealAccess)symbol(lib, "fmi2SetReal");
    StateAccess get_state = (StateAccess)symbol(lib, "fmi2GetFMUstate");
    SetState set_state = (SetState)symbol(lib, "fmi2SetFMUstate");
    StateAccess free_state = (StateAccess)symbol(lib, "fmi2FreeFMUstate");
    StateSize state_size = (StateSize)symbol(lib, "fmi2SerializedFMUstateSize");
    Serialize serialize = (Serialize)symbol(lib, "fmi2SerializeFMUstate");
    Deserialize deserialize = (Deserialize)symbol(lib, "fmi2DeSerializeFMUstate");
    printf("types %s, version %s\n", types(), version());

    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    /* A resource location that is not a file: URI: no instance, and the log says why. */
    if (instantiate("nowhere", fmi2CoSimulation, guid, "http://example.org/r", &callbacks, 0, 1)) {
        printf("FAIL: instantiated with an http: resource location\n");
        failures++;
    }
    fmi2Component c = instantiate("harness", fmi2CoSimulation, guid, resources, &callbacks, 0, 1);
    if (!c) {
        printf("FAIL: fmi2Instantiate with %s returned NULL\n", resources);
        return 1;
    }
    expect(set_logging(c, 1, 0, NULL), fmi2OK, "fmi2SetDebugLogging");
    for (int a = 7; a < first_output; a++) {
        char *end;
        fmi2ValueReference ref = (fmi2ValueReference)strtoul(argv[a] + 4, &end, 10);
        fmi2Real value = strtod(end + 1, NULL);
        expect(set_real(c, &ref, 1, &value), fmi2OK, argv[a]);
    }
    expect(setup(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK, "fmi2SetupExperiment");
    expect(enter_init(c), fmi2OK, "fmi2EnterInitializationMode");
    expect(exit_init(c), fmi2OK, "fmi2ExitInitializationMode");

    /* A run, with an FMU state taken halfway and written to bytes. */
    int half = steps / 2;
    fmi2FMUstate halfway = NULL;
    fmi2Byte *bytes = NULL;
    size_t size = 0;
    for (int k = 0; k < steps; k++) {
        if (k == half) {
            expect(get_state(c, &halfway), fmi2OK, "fmi2GetFMUstate");
            expect(state_size(c, halfway, &size), fmi2OK, "fmi2SerializedFMUstateSize");
            bytes = malloc(size);
            expect(serialize(c, halfway, bytes, size), fmi2OK, "fmi2SerializeFMUstate");
            printf("state at step %d: %zu bytes\n", k, size);
        }
        expect(do_step(c, k * h, h, 1), fmi2OK, "fmi2DoStep");
        expect(get_real(c, vr, n, values), fmi2OK, "fmi2GetReal");
        printf("step %d", k + 1);
        for (size_t i = 0; i < n; i++) {
            after[(size_t)k * n + i] = bits(values[i]);
            printf(" %016" PRIx64, bits(values[i]));
        }
        printf("\n");
    }

    /* The second half again, from the state read back from its bytes: the same bits. */
    fmi2FMUstate restored = NULL;
    expect(deserialize(c, bytes, size, &restored), fmi2OK, "fmi2DeSerializeFMUstate");
    expect(set_state(c, restored), fmi2OK, "fmi2SetFMUstate");
    int same = 1;
    for (int k = half; k < steps; k++) {
        expect(do_step(c, k * h, h, 1), fmi2OK, "fmi2DoStep (after the state)");
        expect(get_real(c, vr, n, values), fmi2OK, "fmi2GetReal (after the state)");
        for (size_t i = 0; i < n; i++) same &= bits(values[i]) == after[(size_t)k * n + i];
    }
    printf("second half from the deserialized state: %s\n", same ? "the same bits" : "DIFFERENT");
    if (!same) failures++;
    expect(free_state(c, &halfway), fmi2OK, "fmi2FreeFMUstate");
    expect(free_state(c, &restored), fmi2OK, "fmi2FreeFMUstate");

    /* A refused input: fmi2Error, and the log names the variable and the value. */
    fmi2Real nan_value = strtod("nan", NULL);
    expect(set_real(c, &bad_input, 1, &nan_value), fmi2Error, "fmi2SetReal(NaN)");
    printf("fmi2Terminate after fmi2Error: %d\n", (int)terminate(c));
    free_instance(c);
    free(bytes);
    free(after);
    free(values);
    free(vr);
    printf("%s\n", failures ? "FAILED" : "done");
    return failures ? 1 : 0;
}
