/* A full FMI 2.0 co-simulation lifecycle of the packaged AxleBoxBearing library, loaded with
 * dlopen, for valgrind (make test-valgrind): instantiate, setup, initialize, 20 steps, get and
 * set, get/set/serialize/deserialize/free FMU state, an error, terminate, reset, free.
 * The logger is a real variadic function that formats with the format it is given, so an FMU
 * that passed a message as the format would be caught (the instance name holds %s%n%d).
 * Exit status 0 if every call answered as expected. Usage: lifecycle_driver <library.so> <GUID> */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../include/fmi2_interface.h"

static int environment_token;
static int log_lines, failures;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String format, ...) {
    char message[4096];
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    if (env != &environment_token || strcmp(format, "%s") != 0 || name == NULL) {
        fprintf(stderr, "bad logger arguments\n");
        failures++;
    }
    (void)status;
    (void)category;
    log_lines++;
}

/* Each export with its type from the header, e.g. fmi2DoStepTYPE *fmi2DoStep. */
#define LOAD(name) name##TYPE *name = (name##TYPE *)dlsym(library, #name); \
    if (!name) { fprintf(stderr, "missing %s\n", #name); return 2; }
#define EXPECT(call, expected) do { fmi2Status s_ = (call); if (s_ != (expected)) { \
    fprintf(stderr, "%s:%d: %s returned %d, expected %d\n", __FILE__, __LINE__, #call, s_, \
    expected); failures++; } } while (0)

int main(int argc, char **argv) {
    if (argc != 3) return 2;
    void *library = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!library) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    LOAD(fmi2Instantiate)
    LOAD(fmi2FreeInstance)
    LOAD(fmi2SetupExperiment)
    LOAD(fmi2EnterInitializationMode)
    LOAD(fmi2ExitInitializationMode)
    LOAD(fmi2Terminate)
    LOAD(fmi2Reset)
    LOAD(fmi2GetReal)
    LOAD(fmi2SetReal)
    LOAD(fmi2GetInteger)
    LOAD(fmi2DoStep)
    LOAD(fmi2GetFMUstate)
    LOAD(fmi2SetFMUstate)
    LOAD(fmi2FreeFMUstate)
    LOAD(fmi2SerializedFMUstateSize)
    LOAD(fmi2SerializeFMUstate)
    LOAD(fmi2DeSerializeFMUstate)
    LOAD(fmi2SetDebugLogging)

    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, &environment_token};
    fmi2CallbackFunctions no_logger = {NULL, calloc, free, NULL, &environment_token};
    if (fmi2Instantiate("x", 1, argv[2], "file:///tmp", &no_logger, 0, 1) != NULL) failures++;

    char name[10016];
    strcpy(name, "%s%n%d");
    memset(name + 6, 'n', 10000);
    name[10006] = '\0';
    fmi2Component c = fmi2Instantiate(name, 1, argv[2], "file:///tmp", &callbacks, 0, 1);
    if (!c) { fprintf(stderr, "instantiate failed\n"); return 1; }
    const fmi2ValueReference speed = 40, substep = 15, count = 1, unknown = 999999;
    EXPECT(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 1.0), 0);
    EXPECT(fmi2EnterInitializationMode(c), 0);
    double h_sub = 1e-6;
    EXPECT(fmi2SetReal(c, &substep, 1, &h_sub), 0);
    EXPECT(fmi2ExitInitializationMode(c), 0);
    double t = 0.0, h = 1e-4, value = 0.0;
    fmi2FMUstate state = NULL, copy = NULL;
    for (int n = 0; n < 20; n++) {
        EXPECT(fmi2DoStep(c, n * h, h, 1), 0);
        EXPECT(fmi2GetReal(c, &speed, 1, &value), 0);
        double new_speed = 100.0 + n;
        EXPECT(fmi2SetReal(c, &speed, 1, &new_speed), 0);
        if (n == 9) EXPECT(fmi2GetFMUstate(c, &state), 0);
    }
    t = 20 * h;
    /* Output buffers straight from malloc, never initialised: the FMU must write every slot
       without reading it (valgrind reports a branch on an unwritten one below). */
    {
        const fmi2ValueReference three[3] = {speed, speed, substep};
        double *fresh = malloc(3 * sizeof(double));
        size_t *fresh_size = malloc(sizeof(size_t));
        EXPECT(fmi2GetReal(c, three, 3, fresh), 0);
        EXPECT(fmi2SerializedFMUstateSize(c, state, fresh_size), 0);
        if (!(fresh[0] == 119.0 && fresh[1] == 119.0 && fresh[2] == h_sub && *fresh_size > 0)) {
            fprintf(stderr, "uninitialised output buffers: got %g %g %g, size %zu\n", fresh[0],
                    fresh[1], fresh[2], *fresh_size);
            return 1;
        }
        free(fresh);
        free(fresh_size);
    }
    int rollers = 0;
    EXPECT(fmi2GetInteger(c, &count, 1, &rollers), 0);
    size_t size = 0;
    EXPECT(fmi2SerializedFMUstateSize(c, state, &size), 0);
    char *blob = malloc(size);
    EXPECT(fmi2SerializeFMUstate(c, state, blob, size), 0);
    EXPECT(fmi2DeSerializeFMUstate(c, blob, size, &copy), 0);
    blob[size / 2] ^= 1;
    fmi2FMUstate refused = NULL;
    EXPECT(fmi2DeSerializeFMUstate(c, blob, size, &refused), 3);
    EXPECT(fmi2DeSerializeFMUstate(c, blob, size - 7, &refused), 3);
    EXPECT(fmi2SetFMUstate(c, copy), 0);
    EXPECT(fmi2DoStep(c, 10 * h, h, 1), 0);
    EXPECT(fmi2SetFMUstate(c, state), 0);
    const char *categories[] = {"%n%s%n"};
    EXPECT(fmi2SetDebugLogging(c, 1, 1, categories), 3);       /* logged with a % name */
    EXPECT(fmi2GetReal(c, &unknown, 1, &value), 3);
    EXPECT(fmi2DoStep(c, t, h, 1), 3);                            /* state Error */
    EXPECT(fmi2SetFMUstate(c, copy), 0);
    EXPECT(fmi2FreeFMUstate(c, &copy), 0);
    EXPECT(fmi2FreeFMUstate(c, &state), 0);
    EXPECT(fmi2Terminate(c), 0);
    EXPECT(fmi2Reset(c), 0);
    EXPECT(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
    EXPECT(fmi2EnterInitializationMode(c), 0);
    EXPECT(fmi2ExitInitializationMode(c), 0);
    EXPECT(fmi2DoStep(c, 0.0, h, 1), 0);
    fmi2FreeInstance(c);                                          /* without fmi2Terminate */
    fmi2FreeInstance(NULL);
    free(blob);
    /* KEEP_LIBRARY=1 skips dlclose so that valgrind can name the frames in the library. */
    if (!getenv("KEEP_LIBRARY")) dlclose(library);
    printf("lifecycle driver: %d log lines, %d failures\n", log_lines, failures);
    return failures == 0 ? 0 : 1;
}
