// C++ harness: an importer that dlopens binaries/linux64/ShellBearing.so from an unzipped
// ShellBearing.fmu, resolves every one of the 34 FMI 2.0 functions by name, instantiates
// with the FMU's resources and GUID, simulates, and checks:
//  - the film force summed over the shells equals the total film force (conservation);
//  - every communication point is landed on: internal_steps = duration / 4 µs exactly;
//  - fmi2GetFMUstate/fmi2SetFMUstate and serialize/deserialize reproduce the run bit for bit.
// Run under valgrind by tests/fmu.sh (memcheck: no invalid access, no definite leak).
//
//   harness UNZIPPED_FMU_DIR DURATION_SECONDS
#include "fmi2FunctionTypes.h"

#include <dlfcn.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

int failures = 0;

#define CHECK(cond, what)                                                        \
    do {                                                                         \
        if (!(cond)) {                                                           \
            std::fprintf(stderr, "FAILED %s:%d: %s\n", __FILE__, __LINE__, what); \
            ++failures;                                                          \
        }                                                                        \
    } while (0)

void logger(fmi2ComponentEnvironment, fmi2String instance, fmi2Status status,
            fmi2String category, fmi2String message, ...) {
    char text[4096];
    va_list args;
    va_start(args, message);
    std::vsnprintf(text, sizeof text, message, args);
    va_end(args);
    std::fprintf(stderr, "[%s %d %s] %s\n", instance, static_cast<int>(status), category, text);
}

struct Api {
    void *lib = nullptr;
    template <typename F> void get(F *&f, const char *name) {
        f = reinterpret_cast<F *>(dlsym(lib, name));
        if (!f) {
            std::fprintf(stderr, "FAILED: %s is not exported\n", name);
            ++failures;
        }
    }
#define FMI2_FUNCTIONS(X)                                                                   \
    X(GetTypesPlatform) X(GetVersion) X(SetDebugLogging) X(Instantiate) X(FreeInstance)     \
    X(SetupExperiment) X(EnterInitializationMode) X(ExitInitializationMode) X(Terminate)    \
    X(Reset) X(GetReal) X(GetInteger) X(GetBoolean) X(GetString) X(SetReal) X(SetInteger)   \
    X(SetBoolean) X(SetString) X(GetFMUstate) X(SetFMUstate) X(FreeFMUstate)               \
    X(SerializedFMUstateSize) X(SerializeFMUstate) X(DeSerializeFMUstate)                  \
    X(GetDirectionalDerivative) X(SetRealInputDerivatives) X(GetRealOutputDerivatives)     \
    X(DoStep) X(CancelStep) X(GetStatus) X(GetRealStatus) X(GetIntegerStatus)              \
    X(GetBooleanStatus) X(GetStringStatus)
#define DECLARE(name) fmi2##name##TYPE *name = nullptr;
    FMI2_FUNCTIONS(DECLARE)
#define RESOLVE(name) get(name, "fmi2" #name);
    int resolve() {
        int n = 0;
#define COUNT(name) ++n;
        FMI2_FUNCTIONS(RESOLVE)
        FMI2_FUNCTIONS(COUNT)
        return n;
    }
};

std::string attribute(const std::string &xml, const std::string &anchor, const std::string &attr) {
    std::size_t at = xml.find(anchor);
    if (at == std::string::npos) return "";
    std::size_t start = xml.find(attr + "=\"", at);
    if (start == std::string::npos) return "";
    start += attr.size() + 2;
    return xml.substr(start, xml.find('"', start) - start);
}

struct Run {
    std::vector<double> y, force;
};

}  // namespace

int main(int argc, char **argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s UNZIPPED_FMU_DIR DURATION_SECONDS\n", argv[0]);
        return 2;
    }
    const std::string dir = argv[1];
    const double duration = std::atof(argv[2]);
    std::ifstream in(dir + "/modelDescription.xml");
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string xml = buffer.str();
    const std::string guid = attribute(xml, "<fmiModelDescription", "guid");
    auto vr = [&](const std::string &name) {
        const std::string v = attribute(xml, "name=\"" + name + "\"", "valueReference");
        if (v.empty()) {
            std::fprintf(stderr, "no variable %s\n", name.c_str());
            std::exit(2);
        }
        return static_cast<fmi2ValueReference>(std::stoul(v));
    };

    Api api;
    api.lib = dlopen((dir + "/binaries/linux64/ShellBearing.so").c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!api.lib) {
        std::fprintf(stderr, "dlopen: %s\n", dlerror());
        return 1;
    }
    CHECK(api.resolve() == 34, "34 functions");
    if (failures) return 1;

    const std::string resources = "file://" + dir + "/resources";
    fmi2CallbackFunctions callbacks = {logger, nullptr, nullptr, nullptr, nullptr};
    fmi2Component c = api.Instantiate("cpp-harness", fmi2CoSimulation, guid.c_str(),
                                      resources.c_str(), &callbacks, fmi2False, fmi2False);
    CHECK(c != nullptr, "fmi2Instantiate");
    if (!c) return 1;
    CHECK(api.SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) == fmi2OK, "setup");
    CHECK(api.EnterInitializationMode(c) == fmi2OK, "enter");
    CHECK(api.ExitInitializationMode(c) == fmi2OK, "exit");

    // Count the shells from the variable names of this bundle.
    int n_shells = 0;
    while (xml.find("name=\"shell[" + std::to_string(n_shells + 1) + "].force_y\"") != std::string::npos)
        ++n_shells;
    std::vector<fmi2ValueReference> vrs = {vr("y"), vr("force_y")};
    for (int i = 1; i <= n_shells; ++i) vrs.push_back(vr("shell[" + std::to_string(i) + "].force_y"));
    const fmi2ValueReference steps_vr = vr("internal_steps");

    const double h = 1e-4;
    const int n = static_cast<int>(std::lround(duration / h));
    auto run = [&](int from, int to) {
        Run r;
        std::vector<double> values(vrs.size());
        for (int k = from; k < to; ++k) {
            if (api.DoStep(c, k * h, h, fmi2True) != fmi2OK) {
                CHECK(false, "fmi2DoStep");
                break;
            }
            api.GetReal(c, vrs.data(), vrs.size(), values.data());
            r.y.push_back(values[0]);
            r.force.push_back(values[1]);
            double sum = 0;
            for (std::size_t i = 2; i < values.size(); ++i) sum += values[i];
            CHECK(std::fabs(sum - values[1]) <= 1e-12 * 91.1925, "shell forces sum to the total");
        }
        return r;
    };

    const int half = n / 2;
    run(0, half);
    fmi2FMUstate saved = nullptr;
    CHECK(api.GetFMUstate(c, &saved) == fmi2OK && saved, "fmi2GetFMUstate");
    std::size_t size = 0;
    CHECK(api.SerializedFMUstateSize(c, saved, &size) == fmi2OK && size > 0, "size");
    std::vector<fmi2Byte> bytes(size);
    CHECK(api.SerializeFMUstate(c, saved, bytes.data(), size) == fmi2OK, "serialize");
    const Run first = run(half, n);
    fmi2Integer steps = 0;
    CHECK(api.GetInteger(c, &steps_vr, 1, &steps) == fmi2OK, "internal_steps");
    // 1e-4 s is 25 internal steps of 4 µs.
    CHECK(steps == 25 * n, "every communication point landed on");

    CHECK(api.SetFMUstate(c, saved) == fmi2OK, "fmi2SetFMUstate");
    const Run again = run(half, n);
    CHECK(again.y == first.y && again.force == first.force, "restored run is bit for bit the same");

    fmi2FMUstate restored = nullptr;
    CHECK(api.DeSerializeFMUstate(c, bytes.data(), size, &restored) == fmi2OK, "deserialize");
    CHECK(api.SetFMUstate(c, restored) == fmi2OK, "set deserialized");
    const Run third = run(half, n);
    CHECK(third.y == first.y && third.force == first.force, "deserialized run is bit for bit the same");

    // A damaged buffer is refused, and a saved state brings the instance back.
    bytes[size / 2] ^= 0x10;
    fmi2FMUstate broken = nullptr;
    CHECK(api.DeSerializeFMUstate(c, bytes.data(), size, &broken) == fmi2Error && !broken, "damaged buffer refused");
    CHECK(api.SetFMUstate(c, saved) == fmi2OK, "recover from the error state");

    CHECK(api.FreeFMUstate(c, &saved) == fmi2OK && saved == nullptr, "free state");
    // `restored` is left for fmi2FreeInstance to free (valgrind checks it is).
    CHECK(api.Terminate(c) == fmi2OK, "terminate");
    api.FreeInstance(c);
    dlclose(api.lib);
    std::printf("C++ harness: %d communication steps, y = %.6e m, film force %.6f N\n", n,
                first.y.empty() ? 0.0 : first.y.back(), first.force.empty() ? 0.0 : first.force.back());
    if (failures) {
        std::fprintf(stderr, "C++ harness: %d check(s) failed\n", failures);
        return 1;
    }
    std::printf("C++ harness: all checks passed\n");
    return 0;
}
