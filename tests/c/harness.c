/*
 * C harness: the official FMI 2.0 headers (shipped inside fmpy, fmpy/c-code) and
 * include/shell_bearing.h in ONE translation unit, so any declaration of ours that differs
 * from the standard's fails to compile (-Wall -Wextra -Werror). Linked straight against the
 * library (libshell_bearing.so; shell_bearing.dll when cross-compiled with MinGW, run under
 * wine by tests/cross.sh).
 *
 *   harness MODEL_DESCRIPTION_XML [MOTION_FMU_DIR]
 *
 * With no resources the defaults of 4 shells and 21 stations apply: runs the paper's case for
 * 40 ms and checks the force balance at the steady state (film force + load = 0 within 0.5 %
 * of the load), and that a printf-style logger prints a '%' in a message literally. With
 * MOTION_FMU_DIR (an unzipped ShellBearingMotion.fmu), the same library then runs the
 * motion-driven variant from its resources: the journal held where the force-driven run
 * settled, the film started at its equilibrium there, its film force must carry the load
 * (within 0.5 %) and its directional derivative be -kxx; and a resource location that does
 * not exist must give a warning that names it in the platform's spelling. Exit status 0 when
 * every check passes.
 *
 *   harness --run FMU_DIR RESOURCE_URI OUT [--save K STATE | --restore K STATE]
 *
 * Runs the default experiment of the unzipped FMU in FMU_DIR (its modelDescription.xml and
 * GUID, resources at RESOURCE_URI) and writes every output at every communication point to
 * OUT, one line a point: its index, then each value as its bits in hex (Real) or in decimal,
 * so two runs compare to the bit with cmp. --save writes the serialized FMU state after
 * point K to STATE; --restore starts from STATE instead, at point K, and writes the points
 * from K on.
 *
 *   harness --load BINARY
 *
 * Loads BINARY (the FMU's ShellBearing.dll or .so) by its path, as importers do, resolves
 * the 34 FMI 2.0 functions by name and calls fmi2GetVersion through the pointer.
 */
#include "fmi2Functions.h"
#include "shell_bearing.h"

#include <inttypes.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common.h"

#ifdef _WIN32
#include <windows.h>
#else
#include <dlfcn.h>
#endif

static char last_message[4096];
static char last_warning[4096];

/* A printf-style logger, as most importers have. */
static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    va_start(args, message);
    vsnprintf(last_message, sizeof last_message, message, args);
    va_end(args);
    if (status == fmi2Warning) memcpy(last_warning, last_message, sizeof last_warning);
    fprintf(stderr, "[%s %d %s] %s\n", instance, (int)status, category, last_message);
}

static fmi2ValueReference vr_of(const char *xml, const char *name) {
    char anchor[128], value[32];
    snprintf(anchor, sizeof anchor, "name=\"%s\"", name);
    if (!attribute(xml, anchor, "valueReference", value, sizeof value)) {
        fprintf(stderr, "no variable %s in modelDescription.xml\n", name);
        exit(2);
    }
    return (fmi2ValueReference)strtoul(value, NULL, 10);
}

/* The file: URI of the directory `dir` followed by `suffix` (both in the platform's spelling),
 * as importers write it: file:///tmp/a%20b on POSIX, file:///C:/a%20b on Windows. */
static void file_uri(const char *dir, const char *suffix, char *out, size_t size) {
    const char *parts[2];
    size_t n = 0;
    int i;
    parts[0] = dir;
    parts[1] = suffix;
    n += (size_t)snprintf(out, size, "file://%s", dir[0] != '\0' && dir[1] == ':' ? "/" : "");
    for (i = 0; i < 2; i++) {
        const unsigned char *p;
        for (p = (const unsigned char *)parts[i]; *p && n + 4 < size; p++) {
            if (*p == '\\') {
                out[n++] = '/';
            } else if ((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') ||
                       (*p >= '0' && *p <= '9') || strchr("/-_.~:", *p)) {
                out[n++] = (char)*p;
            } else {
                n += (size_t)snprintf(out + n, size - n, "%%%02X", *p);
            }
        }
    }
    out[n] = '\0';
}

/* The outputs of a modelDescription.xml, by type. */
typedef struct {
    fmi2ValueReference *vr[3];
    size_t count[3];
} Outputs;

enum { OUT_REAL, OUT_INTEGER, OUT_BOOLEAN };

static Outputs outputs_of(const char *xml) {
    static const char *const types[3] = {"<Real", "<Integer", "<Boolean"};
    Outputs o;
    const char *p = xml;
    int t;
    for (t = 0; t < 3; t++) {
        o.vr[t] = malloc(strlen(xml) / 64 * sizeof(fmi2ValueReference) + 1);
        o.count[t] = 0;
    }
    while ((p = strstr(p, "<ScalarVariable ")) != NULL) {
        const char *end = strstr(p, "</ScalarVariable>");
        char block[4096], value[32];
        size_t n;
        if (!end || (n = (size_t)(end - p)) >= sizeof block) {
            fprintf(stderr, "a ScalarVariable in modelDescription.xml is not closed\n");
            exit(2);
        }
        memcpy(block, p, n);
        block[n] = '\0';
        p = end;
        if (!strstr(block, "causality=\"output\"")) continue;
        if (!attribute(block, "<ScalarVariable", "valueReference", value, sizeof value)) exit(2);
        for (t = 0; t < 3; t++) {
            if (strstr(block, types[t])) {
                o.vr[t][o.count[t]++] = (fmi2ValueReference)strtoul(value, NULL, 10);
                break;
            }
        }
        if (t == 3) {
            fprintf(stderr, "an output of a type other than Real, Integer, Boolean\n");
            exit(2);
        }
    }
    return o;
}

/* One line of `out`: the point's index, then every output (Real as its bits). */
static int write_outputs(FILE *out, fmi2Component c, const Outputs *o, long k) {
    static fmi2Real reals[4096];
    static fmi2Integer integers[4096];
    static fmi2Boolean booleans[4096];
    size_t i;
    if (o->count[OUT_REAL] > 4096 || o->count[OUT_INTEGER] > 4096 || o->count[OUT_BOOLEAN] > 4096) return 0;
    if (fmi2GetReal(c, o->vr[OUT_REAL], o->count[OUT_REAL], reals) != fmi2OK ||
        fmi2GetInteger(c, o->vr[OUT_INTEGER], o->count[OUT_INTEGER], integers) != fmi2OK ||
        fmi2GetBoolean(c, o->vr[OUT_BOOLEAN], o->count[OUT_BOOLEAN], booleans) != fmi2OK)
        return 0;
    fprintf(out, "%ld", k);
    for (i = 0; i < o->count[OUT_REAL]; i++) {
        uint64_t bits;
        memcpy(&bits, &reals[i], sizeof bits);
        fprintf(out, " %016" PRIx64, bits);
    }
    for (i = 0; i < o->count[OUT_INTEGER]; i++) fprintf(out, " %d", (int)integers[i]);
    for (i = 0; i < o->count[OUT_BOOLEAN]; i++) fprintf(out, " %d", booleans[i] ? 1 : 0);
    fprintf(out, "\n");
    return 1;
}

/* --run: the default experiment of the FMU in `dir`, every output at every point to `path`. */
static int run(const char *dir, const char *uri, const char *path, const char *mode, long at,
               const char *state_path) {
    char md[4096], guid[64], start_text[32], stop_text[32], step_text[32];
    char *xml;
    Outputs o;
    FILE *out, *f;
    fmi2Component c;
    fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};
    double start, stop, h;
    long k = 0, first, n;
    int t;

    snprintf(md, sizeof md, "%s/modelDescription.xml", dir);
    xml = read_file(md);
    if (!xml || !attribute(xml, "<fmiModelDescription", "guid", guid, sizeof guid) ||
        !attribute(xml, "<DefaultExperiment", "startTime", start_text, sizeof start_text) ||
        !attribute(xml, "<DefaultExperiment", "stopTime", stop_text, sizeof stop_text) ||
        !attribute(xml, "<DefaultExperiment", "stepSize", step_text, sizeof step_text)) {
        fprintf(stderr, "cannot read the GUID and the default experiment from %s\n", md);
        return 2;
    }
    start = strtod(start_text, NULL);
    stop = strtod(stop_text, NULL);
    h = strtod(step_text, NULL);
    n = lround((stop - start) / h);
    o = outputs_of(xml);
    c = fmi2Instantiate("c-harness-run", fmi2CoSimulation, guid, uri, &callbacks, fmi2False,
                        fmi2False);
    CHECK(c != NULL, "fmi2Instantiate with resources at %s", uri);
    if (!c) return 1;
    CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, start, fmi2True, stop) == fmi2OK, "setup");
    CHECK(fmi2EnterInitializationMode(c) == fmi2OK, "enter");
    CHECK(fmi2ExitInitializationMode(c) == fmi2OK, "exit");
    if (mode && strcmp(mode, "--restore") == 0) {
        char *bytes;
        long size;
        fmi2FMUstate state = NULL;
        f = fopen(state_path, "rb");
        CHECK(f != NULL, "open %s", state_path);
        if (!f) return 1;
        fseek(f, 0, SEEK_END);
        size = ftell(f);
        fseek(f, 0, SEEK_SET);
        bytes = malloc((size_t)size);
        CHECK(bytes && fread(bytes, 1, (size_t)size, f) == (size_t)size, "read %s", state_path);
        fclose(f);
        CHECK(fmi2DeSerializeFMUstate(c, (const fmi2Byte *)bytes, (size_t)size, &state) == fmi2OK,
              "fmi2DeSerializeFMUstate of %ld bytes", size);
        CHECK(fmi2SetFMUstate(c, state) == fmi2OK, "fmi2SetFMUstate");
        CHECK(fmi2FreeFMUstate(c, &state) == fmi2OK, "fmi2FreeFMUstate");
        free(bytes);
        k = at;
    }
    first = k;
    out = fopen(path, "wb");
    CHECK(out != NULL, "open %s", path);
    if (!out || failures) return 1;
    for (;; k++) {
        if (!write_outputs(out, c, &o, k)) {
            CHECK(0, "the outputs at point %ld", k);
            break;
        }
        if (mode && strcmp(mode, "--save") == 0 && k == at) {
            fmi2FMUstate state = NULL;
            size_t size = 0;
            char *bytes;
            CHECK(fmi2GetFMUstate(c, &state) == fmi2OK, "fmi2GetFMUstate");
            CHECK(fmi2SerializedFMUstateSize(c, state, &size) == fmi2OK, "state size");
            bytes = malloc(size);
            CHECK(bytes && fmi2SerializeFMUstate(c, state, (fmi2Byte *)bytes, size) == fmi2OK,
                  "fmi2SerializeFMUstate");
            CHECK(fmi2FreeFMUstate(c, &state) == fmi2OK, "fmi2FreeFMUstate");
            f = fopen(state_path, "wb");
            CHECK(f && fwrite(bytes, 1, size, f) == size && fclose(f) == 0, "write %s",
                  state_path);
            free(bytes);
        }
        if (k == n) break;
        if (fmi2DoStep(c, start + (double)k * h, h, fmi2True) != fmi2OK) {
            CHECK(0, "fmi2DoStep at point %ld", k);
            break;
        }
    }
    CHECK(fclose(out) == 0, "close %s", path);
    printf("C harness, run: %ld points of %zu Real, %zu Integer, %zu Boolean outputs to %s\n",
           n - first + 1, o.count[OUT_REAL], o.count[OUT_INTEGER], o.count[OUT_BOOLEAN], path);
    CHECK(fmi2Terminate(c) == fmi2OK, "terminate");
    fmi2FreeInstance(c);
    for (t = 0; t < 3; t++) free(o.vr[t]);
    free(xml);
    return failures ? 1 : 0;
}

/* --load: the binary by its path, every function resolved by name. */
static int load_binary(const char *path) {
    static const char *const names[34] = {
        "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate",
        "fmi2FreeInstance", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
        "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal",
        "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger",
        "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate",
        "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate", "fmi2GetDirectionalDerivative",
        "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives", "fmi2DoStep",
        "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
        "fmi2GetBooleanStatus", "fmi2GetStringStatus"};
    fmi2GetVersionTYPE *version = NULL;
    int i;
#ifdef _WIN32
    HMODULE lib = LoadLibraryA(path);
    CHECK(lib != NULL, "LoadLibrary %s: error %lu", path, (unsigned long)GetLastError());
    if (!lib) return 1;
    for (i = 0; i < 34; i++) {
        FARPROC f = GetProcAddress(lib, names[i]);
        CHECK(f != NULL, "%s is not exported", names[i]);
        if (i == 1 && f) memcpy(&version, &f, sizeof version);
    }
#else
    void *lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    CHECK(lib != NULL, "dlopen %s: %s", path, dlerror());
    if (!lib) return 1;
    for (i = 0; i < 34; i++) {
        void *f = dlsym(lib, names[i]);
        CHECK(f != NULL, "%s is not exported", names[i]);
        if (i == 1 && f) memcpy(&version, &f, sizeof version);
    }
#endif
    CHECK(version && strcmp(version(), fmi2Version) == 0, "fmi2GetVersion through the pointer");
    printf("C harness, load: %s exports the 34 functions\n", path);
    return failures ? 1 : 0;
}

/* The motion-driven variant of the unzipped FMU in `dir`, the journal held at (x, y). */
static void motion(const char *dir, double x, double y, double load) {
    char path[4096], uri[4200], guid[64];
    char *xml;
    fmi2Component c;
    fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};
    fmi2ValueReference vrs[2], known, unknown, state;
    fmi2Real values[2] = {x, y}, force[2], derivative = 0.0, kxx = 0.0, one = 1.0;
    fmi2Integer equilibrium = 1;
    double t = 0.0;
    int k;

    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    xml = read_file(path);
    if (!xml || !attribute(xml, "<fmiModelDescription", "guid", guid, sizeof guid)) {
        fprintf(stderr, "cannot read the GUID from %s\n", path);
        failures++;
        return;
    }
    file_uri(dir, "/resources", uri, sizeof uri);
    c = fmi2Instantiate("c-harness-motion", fmi2CoSimulation, guid, uri, &callbacks, fmi2False,
                        fmi2False);
    CHECK(c != NULL, "fmi2Instantiate of the motion variant");
    if (!c) return;
    vrs[0] = vr_of(xml, "x");
    vrs[1] = vr_of(xml, "y");
    state = vr_of(xml, "initial_state");
    CHECK(fmi2SetReal(c, vrs, 2, values) == fmi2OK, "set x, y");
    CHECK(fmi2SetInteger(c, &state, 1, &equilibrium) == fmi2OK, "initial_state");
    CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK, "setup");
    CHECK(fmi2EnterInitializationMode(c) == fmi2OK, "enter");
    CHECK(fmi2ExitInitializationMode(c) == fmi2OK, "exit");
    for (k = 0; k < 10; k++) {
        CHECK(fmi2SetReal(c, vrs, 2, values) == fmi2OK, "set x, y");
        CHECK(fmi2DoStep(c, t, 4e-5, fmi2True) == fmi2OK, "fmi2DoStep at %g", t);
        t += 4e-5;
    }
    vrs[0] = vr_of(xml, "force_x");
    vrs[1] = vr_of(xml, "force_y");
    CHECK(fmi2GetReal(c, vrs, 2, force) == fmi2OK, "force");
    printf("C harness, motion variant: journal held at (%g, %g) m, film force (%g, %g) N\n", x,
           y, force[0], force[1]);
    CHECK(fabs(force[1] + load) < 0.005 * load && fabs(force[0]) < 0.005 * load,
          "the film force (%g, %g) does not carry the load %g", force[0], force[1], load);
    known = vr_of(xml, "x");
    unknown = vr_of(xml, "force_x");
    CHECK(fmi2GetDirectionalDerivative(c, &unknown, 1, &known, 1, &one, &derivative) == fmi2OK,
          "directional derivative");
    known = vr_of(xml, "kxx");
    CHECK(fmi2GetReal(c, &known, 1, &kxx) == fmi2OK, "kxx");
    CHECK(kxx > 0 && fabs(derivative + kxx) <= 1e-12 * kxx, "d force_x/dx = %g, kxx = %g",
          derivative, kxx);
    fmi2FreeInstance(c);

    /* A resource location that does not exist: the defaults (here not this bundle's, so the
     * GUID check refuses it), and first a warning that names the location as this
     * platform spells it. */
    file_uri(dir, "/no such dir/resources", uri, sizeof uri);
    last_warning[0] = '\0';
    c = fmi2Instantiate("c-harness-missing", fmi2CoSimulation, guid, uri, &callbacks, fmi2False,
                        fmi2False);
    CHECK(c == NULL, "fmi2Instantiate with no resources at %s", uri);
    CHECK(strstr(last_warning, "holds no shell_bearing.cfg") && strstr(last_warning, "does not exist"),
          "the warning for %s: %s", uri, last_warning);
#ifdef _WIN32
    CHECK(strstr(last_warning, "\\no such dir\\resources") != NULL, "a Windows path: %s", last_warning);
#else
    CHECK(strstr(last_warning, "/no such dir/resources") != NULL, "a POSIX path: %s", last_warning);
#endif
    free(xml);
}

int main(int argc, char **argv) {
    char guid[64];
    char *xml;
    fmi2Component c;
    fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};
    fmi2ValueReference vrs[4];
    fmi2Real values[4];
    fmi2Integer steps = 0;
    const double h = 4e-5;
    double t = 0.0, load, imbalance;
    int k;
    const char *odd[1] = {"100%d%s"};

    if (argc >= 5 && strcmp(argv[1], "--run") == 0 &&
        (argc == 5 || (argc == 8 && (strcmp(argv[5], "--save") == 0 ||
                                     strcmp(argv[5], "--restore") == 0)))) {
        return run(argv[2], argv[3], argv[4], argc == 8 ? argv[5] : NULL,
                   argc == 8 ? strtol(argv[6], NULL, 10) : 0, argc == 8 ? argv[7] : NULL);
    }
    if (argc == 3 && strcmp(argv[1], "--load") == 0) return load_binary(argv[2]);
    if (argc != 2 && argc != 3) {
        fprintf(stderr,
                "usage: %s MODEL_DESCRIPTION_XML [MOTION_FMU_DIR]\n"
                "       %s --run FMU_DIR RESOURCE_URI OUT [--save K STATE | --restore K STATE]\n"
                "       %s --load BINARY\n",
                argv[0], argv[0], argv[0]);
        return 2;
    }
    xml = read_file(argv[1]);
    if (!xml || !attribute(xml, "<fmiModelDescription", "guid", guid, sizeof guid)) {
        fprintf(stderr, "cannot read the GUID from %s\n", argv[1]);
        return 2;
    }
    CHECK(strcmp(fmi2GetVersion(), fmi2Version) == 0, "version %s", fmi2GetVersion());
    CHECK(strcmp(fmi2GetTypesPlatform(), fmi2TypesPlatform) == 0, "platform");

    /* No resource location: a library linked straight from C uses 4 shells, 21 stations. */
    c = fmi2Instantiate("c-harness", fmi2CoSimulation, guid, NULL, &callbacks, fmi2False, fmi2False);
    CHECK(c != NULL, "fmi2Instantiate");
    if (!c) return 1;
    CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 0.04) == fmi2OK, "setup");
    CHECK(fmi2EnterInitializationMode(c) == fmi2OK, "enter");
    CHECK(fmi2ExitInitializationMode(c) == fmi2OK, "exit");
    for (k = 0; k < 1000; k++) {
        fmi2Status s = fmi2DoStep(c, t, h, fmi2True);
        if (s != fmi2OK) {
            CHECK(0, "fmi2DoStep at %g: status %d", t, (int)s);
            break;
        }
        t += h;
    }
    vrs[0] = vr_of(xml, "force_x");
    vrs[1] = vr_of(xml, "force_y");
    vrs[2] = vr_of(xml, "load_x");
    vrs[3] = vr_of(xml, "load_y");
    CHECK(fmi2GetReal(c, vrs, 4, values) == fmi2OK, "fmi2GetReal");
    load = hypot(values[2], values[3]);
    imbalance = hypot(values[0] + values[2], values[1] + values[3]) / load;
    printf("C harness: after %g s, film force (%g, %g) N, load (%g, %g) N, imbalance %.3e\n",
           t, values[0], values[1], values[2], values[3], imbalance);
    CHECK(fabs(load - 91.1925) < 1e-12, "load %g", load);
    CHECK(imbalance < 0.005, "force balance off by %g of the load", imbalance);
    vrs[0] = vr_of(xml, "internal_steps");
    CHECK(fmi2GetInteger(c, vrs, 1, &steps) == fmi2OK && steps == 10000, "internal_steps %d", steps);

    /* A '%' in a message comes out literally through vsnprintf. */
    CHECK(fmi2SetDebugLogging(c, fmi2True, 1, odd) == fmi2Error, "unknown category accepted");
    CHECK(strstr(last_message, "`100%d%s`") != NULL, "message printed as: %s", last_message);

    if (argc == 3) {
        vrs[0] = vr_of(xml, "x");
        vrs[1] = vr_of(xml, "y");
        CHECK(fmi2GetReal(c, vrs, 2, values) == fmi2OK, "x, y");
        motion(argv[2], values[0], values[1], load);
    }

    CHECK(fmi2Reset(c) == fmi2OK, "reset");
    fmi2FreeInstance(c);
    free(xml);
    if (failures) {
        fprintf(stderr, "C harness: %d check(s) failed\n", failures);
        return 1;
    }
    printf("C harness: all checks passed\n");
    return 0;
}
