/* The FMU's binary driven from C on every platform it ships for: built with gcc for linux64 and
 * with mingw for win64 (run under Wine here), from the one declaration of the interface,
 * include/fmi2_interface.h. `make test-platforms` runs both builds and compares their files
 * byte for byte.
 *
 *   platform_driver LIBRARY XML refusals            lifecycle refusals that need no Python
 *   platform_driver LIBRARY XML run CASE OUT        30 ms (300 steps of 0.1 ms) of CASE
 *   platform_driver LIBRARY XML resume STATE OUT    restore STATE (a file written by run), 10 ms more
 *   platform_driver LIBRARY XML strict CASE         a strict master (it stops at the first status
 *                                                   other than fmi2OK, as fmusim does) over an
 *                                                   ordinary run: 100 steps of 1 ms
 *
 * CASE: healthy | outer | defects-track (outer, inner and roller defects on a generated track).
 * run writes OUT.outputs (every Real output after each of the first 200 steps, as IEEE doubles
 * in the machine's byte order, little-endian on both platforms), OUT.state (the serialized FMU
 * state after 20 ms) and OUT.continued (the outputs of the last 100 steps, run on without
 * interruption); resume writes OUT.outputs of its 100 steps, which must equal OUT.continued.
 * strict CASE: contact-loss (a rough generated track on Table 1's rigid support at 250 rad/s:
 * the wheel leaves the rail) or coarse-substep (substepSize 5 us, above accuracyLimitSubstep);
 * it must reach the end, and in contact-loss the wheel must have lost contact.
 * Exit status 0 if every call answered as expected. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../include/fmi2_interface.h"

#ifdef _WIN32
#include <windows.h>
typedef HMODULE Library;
static Library open_library(const char *path) { return LoadLibraryA(path); }
static void *symbol(Library library, const char *name) {
    return (void *)GetProcAddress(library, name);
}
#else
#include <dlfcn.h>
typedef void *Library;
static Library open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(Library library, const char *name) { return dlsym(library, name); }
#endif

static int failures, log_lines;
static char last_message[4096];

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String format, ...) {
    va_list args;
    va_start(args, format);
    vsnprintf(last_message, sizeof last_message, format, args);
    va_end(args);
    (void)env, (void)name, (void)status, (void)category;
    log_lines++;
}

#define EXPECT(call, expected)                                                                  \
    do {                                                                                        \
        fmi2Status s_ = (call);                                                                 \
        if (s_ != (expected)) {                                                                 \
            fprintf(stderr, "%s:%d: %s returned %d, expected %d (last log: %s)\n", __FILE__,    \
                    __LINE__, #call, (int)s_, (int)(expected), last_message);                   \
            failures++;                                                                         \
        }                                                                                       \
    } while (0)

/* The exports used here, looked up once. */
static struct {
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2ResetTYPE *Reset;
    fmi2GetRealTYPE *GetReal;
    fmi2GetBooleanTYPE *GetBoolean;
    fmi2SetRealTYPE *SetReal;
    fmi2SetIntegerTYPE *SetInteger;
    fmi2DoStepTYPE *DoStep;
    fmi2GetFMUstateTYPE *GetFMUstate;
    fmi2SetFMUstateTYPE *SetFMUstate;
    fmi2FreeFMUstateTYPE *FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *DeSerializeFMUstate;
} fmi;

#define LOOK_UP(name)                                                                           \
    if (!(fmi.name = (fmi2##name##TYPE *)symbol(library, "fmi2" #name))) {                      \
        fprintf(stderr, "missing fmi2%s\n", #name);                                             \
        return 0;                                                                               \
    }

static int look_up(Library library) {
    LOOK_UP(Instantiate) LOOK_UP(FreeInstance) LOOK_UP(SetupExperiment)
    LOOK_UP(EnterInitializationMode) LOOK_UP(ExitInitializationMode) LOOK_UP(Terminate)
    LOOK_UP(Reset) LOOK_UP(GetReal) LOOK_UP(GetBoolean) LOOK_UP(SetReal) LOOK_UP(SetInteger) LOOK_UP(DoStep)
    LOOK_UP(GetFMUstate) LOOK_UP(SetFMUstate) LOOK_UP(FreeFMUstate)
    LOOK_UP(SerializedFMUstateSize) LOOK_UP(SerializeFMUstate) LOOK_UP(DeSerializeFMUstate)
    return 1;
}

/* The model description, read whole; variables found by plain string search (the file is
 * ours, one ScalarVariable element per declaration). */
static char *xml;
static char guid[128];

static char *read_file(const char *path, size_t *size) {
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *data = malloc((size_t)n + 1);
    if (data && fread(data, 1, (size_t)n, f) != (size_t)n) {
        free(data);
        data = NULL;
    }
    if (data) data[n] = '\0';
    fclose(f);
    if (size) *size = (size_t)n;
    return data;
}

/* The value of attribute `name` in [start, end), or -1. */
static long attribute(const char *start, const char *end, const char *name, char *out,
                      size_t out_size) {
    char key[64];
    snprintf(key, sizeof key, " %s=\"", name);
    const char *at = strstr(start, key);
    if (!at || at >= end) return -1;
    at += strlen(key);
    const char *close = strchr(at, '"');
    size_t n = (size_t)(close - at);
    if (n >= out_size) return -1;
    memcpy(out, at, n);
    out[n] = '\0';
    return (long)n;
}

/* The value reference of the variable called `name` (exits if there is none). */
static fmi2ValueReference vr(const char *name) {
    char key[128], value[32];
    snprintf(key, sizeof key, "<ScalarVariable name=\"%s\"", name);
    const char *at = strstr(xml, key);
    if (!at || attribute(at, strchr(at, '>'), "valueReference", value, sizeof value) < 0) {
        fprintf(stderr, "no variable %s in the model description\n", name);
        exit(2);
    }
    return (fmi2ValueReference)strtoul(value, NULL, 10);
}

/* Every Real output, in file order. */
static fmi2ValueReference outputs[512];
static size_t output_count;

static void find_outputs(void) {
    for (const char *at = strstr(xml, "<ScalarVariable "); at;
         at = strstr(at + 1, "<ScalarVariable ")) {
        const char *end = strstr(at, "</ScalarVariable>");
        const char *head_end = strchr(at, '>');
        char causality[32], value[32];
        if (!end || attribute(at, head_end, "causality", causality, sizeof causality) < 0 ||
            strcmp(causality, "output") != 0)
            continue;
        const char *real = strstr(head_end, "<Real");
        if (!real || real > end || output_count == 512) continue;
        attribute(at, head_end, "valueReference", value, sizeof value);
        outputs[output_count++] = (fmi2ValueReference)strtoul(value, NULL, 10);
    }
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

static fmi2Component instantiate(void) {
    fmi2Component c = fmi.Instantiate("platform", fmi2CoSimulation, guid, "file:///tmp",
                                      &callbacks, fmi2False, fmi2False);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate failed: %s\n", last_message);
        exit(1);
    }
    return c;
}

/* An instance with the default parameters, set up at t = 0 and initialized. */
static fmi2Component initialized(void) {
    fmi2Component c = instantiate();
    EXPECT(fmi.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
    EXPECT(fmi.EnterInitializationMode(c), fmi2OK);
    EXPECT(fmi.ExitInitializationMode(c), fmi2OK);
    return c;
}

static void set_real(fmi2Component c, const char *name, double value) {
    fmi2ValueReference r = vr(name);
    EXPECT(fmi.SetReal(c, &r, 1, &value), fmi2OK);
}

static void set_integer(fmi2Component c, const char *name, int value) {
    fmi2ValueReference r = vr(name);
    EXPECT(fmi.SetInteger(c, &r, 1, &value), fmi2OK);
}

#define STEP 1e-4

/* Steps n = first..last-1 (t = n h), appending every Real output after each to `out`. */
static void steps(fmi2Component c, int first, int last, FILE *out) {
    double values[512];
    for (int n = first; n < last; n++) {
        EXPECT(fmi.DoStep(c, n * STEP, STEP, fmi2True), fmi2OK);
        EXPECT(fmi.GetReal(c, outputs, output_count, values), fmi2OK);
        fwrite(values, sizeof(double), output_count, out);
    }
}

static FILE *open_output(const char *prefix, const char *suffix) {
    char path[4096];
    snprintf(path, sizeof path, "%s.%s", prefix, suffix);
    FILE *f = fopen(path, "wb");
    if (!f) {
        fprintf(stderr, "cannot write %s\n", path);
        exit(2);
    }
    return f;
}

static int run(const char *name, const char *prefix) {
    fmi2Component c = instantiate();
    EXPECT(fmi.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
    EXPECT(fmi.EnterInitializationMode(c), fmi2OK);
    if (strcmp(name, "outer") == 0 || strcmp(name, "defects-track") == 0)
        set_real(c, "outerRaceDefect.width", 3.132e-3);
    if (strcmp(name, "defects-track") == 0) {
        set_real(c, "innerRaceDefect.width", 3.132e-3);
        set_real(c, "rollerDefect.width", 3.132e-3);
        set_integer(c, "track.source", 2);
        set_real(c, "supportStiffness", 1e6);
        set_real(c, "supportDamping", 1e4);
    } else if (strcmp(name, "healthy") != 0 && strcmp(name, "outer") != 0) {
        fprintf(stderr, "unknown case %s\n", name);
        return 2;
    }
    EXPECT(fmi.ExitInitializationMode(c), fmi2OK);
    FILE *out = open_output(prefix, "outputs");
    steps(c, 0, 200, out);
    fclose(out);
    fmi2FMUstate state = NULL;
    size_t size = 0;
    EXPECT(fmi.GetFMUstate(c, &state), fmi2OK);
    EXPECT(fmi.SerializedFMUstateSize(c, state, &size), fmi2OK);
    char *blob = malloc(size);
    EXPECT(fmi.SerializeFMUstate(c, state, blob, size), fmi2OK);
    FILE *f = open_output(prefix, "state");
    fwrite(blob, 1, size, f);
    fclose(f);
    free(blob);
    EXPECT(fmi.FreeFMUstate(c, &state), fmi2OK);
    out = open_output(prefix, "continued");
    steps(c, 200, 300, out);
    fclose(out);
    EXPECT(fmi.Terminate(c), fmi2OK);
    fmi.FreeInstance(c);
    return 0;
}

/* A strict master over an ordinary physical run (see the file's head). */
static int strict(const char *name) {
    fmi2Component c = instantiate();
    fmi2Status s = fmi.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
    if (s == fmi2OK) s = fmi.EnterInitializationMode(c);
    if (strcmp(name, "contact-loss") == 0) {
        set_integer(c, "track.source", 3);
        set_integer(c, "track.seed", 1);
        set_real(c, "shaftSpeed", 250.0);
    } else if (strcmp(name, "coarse-substep") == 0) {
        set_real(c, "substepSize", 5e-6);
    } else {
        fprintf(stderr, "unknown strict case %s\n", name);
        return 2;
    }
    if (s == fmi2OK) s = fmi.ExitInitializationMode(c);
    int done = 0, lost = 0;
    const fmi2ValueReference lost_vr = vr("wheelRailContactLost");
    while (s == fmi2OK && done < 100) {
        s = fmi.DoStep(c, done * 1e-3, 1e-3, fmi2True);
        if (s != fmi2OK) break;
        fmi2Boolean now = fmi2False;
        s = fmi.GetBoolean(c, &lost_vr, 1, &now);
        lost |= now != fmi2False;
        done++;
    }
    printf("strict %s: %d of 100 steps, last status %d, wheel-rail contact %s\n", name, done,
           (int)s, lost ? "lost" : "kept");
    if (s != fmi2OK || done != 100) {
        fprintf(stderr, "strict %s: a strict master stops at status %d after %d steps (last "
                "log: %s)\n", name, (int)s, done, last_message);
        failures++;
    }
    if (strcmp(name, "contact-loss") == 0 && !lost) {
        fprintf(stderr, "strict contact-loss: the wheel never lost contact\n");
        failures++;
    }
    fmi.Terminate(c);
    fmi.FreeInstance(c);
    return 0;
}

static int resume(const char *state_path, const char *prefix) {
    size_t size = 0;
    char *blob = read_file(state_path, &size);
    if (!blob) {
        fprintf(stderr, "cannot read %s\n", state_path);
        return 2;
    }
    fmi2Component c = initialized();
    fmi2FMUstate state = NULL;
    EXPECT(fmi.DeSerializeFMUstate(c, blob, size, &state), fmi2OK);
    EXPECT(fmi.SetFMUstate(c, state), fmi2OK);
    FILE *out = open_output(prefix, "outputs");
    steps(c, 200, 300, out);
    fclose(out);
    EXPECT(fmi.FreeFMUstate(c, &state), fmi2OK);
    fmi.FreeInstance(c);
    free(blob);
    return 0;
}

/* The refusals that need no Python: each returns the documented status, logs, and leaves the
 * instance usable where docs/fmi.md says so. */
static int refusals(void) {
    const fmi2CallbackFunctions no_logger = {NULL, calloc, free, NULL, NULL};
    if (fmi.Instantiate("x", fmi2CoSimulation, guid, "", &no_logger, 0, 0) != NULL) {
        fprintf(stderr, "instantiated without a logger\n");
        failures++;
    }
    if (fmi.Instantiate("x", fmi2CoSimulation, "{wrong}", "", &callbacks, 0, 0) != NULL) {
        fprintf(stderr, "instantiated with a wrong GUID\n");
        failures++;
    }
    if (fmi.Instantiate("x", fmi2CoSimulation, guid, "", NULL, 0, 0) != NULL) {
        fprintf(stderr, "instantiated with NULL callbacks\n");
        failures++;
    }

    /* A bad parameter: refused at fmi2ExitInitializationMode. */
    fmi2Component c = instantiate();
    EXPECT(fmi.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
    EXPECT(fmi.EnterInitializationMode(c), fmi2OK);
    set_integer(c, "rollerCount", 2);
    EXPECT(fmi.ExitInitializationMode(c), fmi2Error);
    if (!strstr(last_message, "rollerCount")) {
        fprintf(stderr, "the refusal does not name rollerCount: %s\n", last_message);
        failures++;
    }
    fmi.FreeInstance(c);

    c = initialized();
    /* A NaN input: Discard, the old value kept, the instance goes on. */
    fmi2ValueReference speed = vr("shaftSpeed");
    double nan_value = NAN, value = 0.0, before = 0.0;
    EXPECT(fmi.GetReal(c, &speed, 1, &before), fmi2OK);
    EXPECT(fmi.SetReal(c, &speed, 1, &nan_value), fmi2Discard);
    EXPECT(fmi.GetReal(c, &speed, 1, &value), fmi2OK);
    if (value != before) {
        fprintf(stderr, "a refused input changed the value: %g\n", value);
        failures++;
    }
    EXPECT(fmi.DoStep(c, 0.0, STEP, fmi2True), fmi2OK);
    /* NULL arguments with a count > 0: Error, nothing written. */
    EXPECT(fmi.GetReal(c, NULL, 1, &value), fmi2Error);
    fmi.FreeInstance(c);

    c = initialized();
    EXPECT(fmi.GetReal(c, &speed, 1, NULL), fmi2Error);
    fmi.FreeInstance(c);

    /* A wrong communication point: Error. */
    c = initialized();
    EXPECT(fmi.DoStep(c, 0.0, STEP, fmi2True), fmi2OK);
    EXPECT(fmi.DoStep(c, 5 * STEP, STEP, fmi2True), fmi2Error);
    fmi.FreeInstance(c);

    /* A corrupt FMU state blob: Error at deserialization, the instance's own state kept. */
    c = initialized();
    EXPECT(fmi.DoStep(c, 0.0, STEP, fmi2True), fmi2OK);
    fmi2FMUstate state = NULL, refused = NULL;
    size_t size = 0;
    EXPECT(fmi.GetFMUstate(c, &state), fmi2OK);
    EXPECT(fmi.SerializedFMUstateSize(c, state, &size), fmi2OK);
    char *blob = malloc(size);
    EXPECT(fmi.SerializeFMUstate(c, state, blob, size), fmi2OK);
    blob[size / 2] ^= 1;
    EXPECT(fmi.DeSerializeFMUstate(c, blob, size, &refused), fmi2Error);
    EXPECT(fmi.DeSerializeFMUstate(c, blob, size - 7, &refused), fmi2Error);
    if (refused != NULL) {
        fprintf(stderr, "a refused blob gave a state\n");
        failures++;
    }
    free(blob);
    EXPECT(fmi.FreeFMUstate(c, &state), fmi2OK);
    EXPECT(fmi.Terminate(c), fmi2OK);
    EXPECT(fmi.Reset(c), fmi2OK);
    EXPECT(fmi.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
    EXPECT(fmi.EnterInitializationMode(c), fmi2OK);
    EXPECT(fmi.ExitInitializationMode(c), fmi2OK);
    EXPECT(fmi.DoStep(c, 0.0, STEP, fmi2True), fmi2OK);
    fmi.FreeInstance(c);
    fmi.FreeInstance(NULL);
    return 0;
}

int main(int argc, char **argv) {
    if (argc < 4) {
        fprintf(stderr, "usage: platform_driver LIBRARY XML refusals|run CASE OUT|resume STATE OUT\n");
        return 2;
    }
    Library library = open_library(argv[1]);
    if (!library) {
        fprintf(stderr, "cannot load %s\n", argv[1]);
        return 2;
    }
    if (!look_up(library)) return 2;
    xml = read_file(argv[2], NULL);
    if (!xml || attribute(xml, xml + strlen(xml), "guid", guid, sizeof guid) < 0) {
        fprintf(stderr, "cannot read the guid from %s\n", argv[2]);
        return 2;
    }
    find_outputs();
    int status;
    if (strcmp(argv[3], "refusals") == 0)
        status = refusals();
    else if (strcmp(argv[3], "run") == 0 && argc == 6)
        status = run(argv[4], argv[5]);
    else if (strcmp(argv[3], "strict") == 0 && argc == 5)
        status = strict(argv[4]);
    else if (strcmp(argv[3], "resume") == 0 && argc == 6)
        status = resume(argv[4], argv[5]);
    else {
        fprintf(stderr, "unknown mode %s\n", argv[3]);
        return 2;
    }
    printf("platform driver %s: %zu outputs, %d log lines, %d failures\n", argv[3], output_count,
           log_lines, failures);
    free(xml);
    return status != 0 ? status : (failures == 0 ? 0 : 1);
}
