/* The helideck and shipmotion FMUs through their FMI 3.0 C ABI, the way an importer drives them: one source
 * for both binaries of both FMUs (the FMI 2.0 twin is harness.c; the same binaries export both).
 *
 *   Linux:   gcc -O1 -o harness3 tests/wine/harness3.c -ldl
 *            ./harness3 UNZIPPED/binaries/x86_64-linux/helideck.so UNZIPPED/resources/ TOKEN run|...
 *   Windows: x86_64-w64-mingw32-gcc -O1 -o harness3.exe tests/wine/harness3.c
 *            wine harness3.exe Z:\UNZIPPED\binaries\x86_64-windows\helideck.dll Z:\UNZIPPED\resources\ TOKEN run|...
 *
 * `run`: harness.c's `run` through FMI 3.0: the roll ramp (1 deg/s) in a 30 kt port-beam wind, quasi-steady,
 * the FMU state got at t = 20 s and set back, serialized into a second instance; every output after every
 * step printed as harness.c prints it, so the lines equal the FMI 2.0 harness's line for line.
 * `events`: the dynamic mode (model.mode = 2) on a wet deck (friction 0.3), no wind, with eventModeUsed and
 * earlyReturnAllowed: 0.1-s steps to the grid, each early return printed as `early T STATUS SLIDE LIFTOFF`,
 * each event handled in Event Mode (fmi3EnterEventMode, fmi3UpdateDiscreteStates, fmi3EnterStepMode), every
 * step end printed as `dynamic T outputs...`.
 * `ship-run`: harness.c's `ship-run` through FMI 3.0.
 * `misuse`: FMI 3.0's own rows: Model Exchange and Scheduled Execution instantiation (NULL), a Float32 get
 * (no such variable), an array length that is not the value references', fmi3DoStep before initialization,
 * fmi3EnterEventMode without eventModeUsed, printed as `misuse NAME STATUS LAST-LOGGED-MESSAGE`.
 * The FMI 3.0 types are declared here from the standard's text (fmi3PlatformTypes.h, fmi3FunctionTypes.h).
 */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE lib_t;
static lib_t lib_open(const char *path) { return LoadLibraryExA(path, NULL, LOAD_WITH_ALTERED_SEARCH_PATH); }
static void *lib_sym(lib_t l, const char *name) { return (void *)GetProcAddress(l, name); }
static void lib_close(lib_t l) { FreeLibrary(l); }
static const char *lib_error(void) {
    static char buf[64];
    snprintf(buf, sizeof buf, "Windows error %lu", (unsigned long)GetLastError());
    return buf;
}
#else
#include <dlfcn.h>
typedef void *lib_t;
static lib_t lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(lib_t l, const char *name) { return dlsym(l, name); }
static void lib_close(lib_t l) { dlclose(l); }
static const char *lib_error(void) { return dlerror(); }
#endif

typedef void *fmi3Instance;
typedef void *fmi3InstanceEnvironment;
typedef void *fmi3FMUState;
typedef uint32_t fmi3ValueReference;
typedef float fmi3Float32;
typedef double fmi3Float64;
typedef int32_t fmi3Int32;
typedef bool fmi3Boolean;
typedef const char *fmi3String;
typedef uint8_t fmi3Byte;
typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;

typedef void (*fmi3LogMessageCallback)(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);
typedef void (*fmi3IntermediateUpdateCallback)(fmi3InstanceEnvironment, fmi3Float64, fmi3Boolean, fmi3Boolean,
                                               fmi3Boolean, fmi3Boolean, fmi3Boolean *, fmi3Float64 *);
typedef void (*fmi3ClockUpdateCallback)(fmi3InstanceEnvironment);
typedef void (*fmi3LockPreemptionCallback)(void);
typedef void (*fmi3UnlockPreemptionCallback)(void);

typedef fmi3Instance (*InstantiateCS)(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3Boolean,
                                      fmi3Boolean, const fmi3ValueReference *, size_t, fmi3InstanceEnvironment,
                                      fmi3LogMessageCallback, fmi3IntermediateUpdateCallback);
typedef fmi3Instance (*InstantiateME)(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean,
                                      fmi3InstanceEnvironment, fmi3LogMessageCallback);
typedef fmi3Instance (*InstantiateSE)(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean,
                                      fmi3InstanceEnvironment, fmi3LogMessageCallback, fmi3ClockUpdateCallback,
                                      fmi3LockPreemptionCallback, fmi3UnlockPreemptionCallback);
typedef void (*FreeInstance)(fmi3Instance);
typedef fmi3Status (*EnterInit)(fmi3Instance, fmi3Boolean, fmi3Float64, fmi3Float64, fmi3Boolean, fmi3Float64);
typedef fmi3Status (*Mode)(fmi3Instance);
typedef fmi3Status (*GetFloat64)(fmi3Instance, const fmi3ValueReference *, size_t, fmi3Float64 *, size_t);
typedef fmi3Status (*SetFloat64)(fmi3Instance, const fmi3ValueReference *, size_t, const fmi3Float64 *, size_t);
typedef fmi3Status (*GetFloat32)(fmi3Instance, const fmi3ValueReference *, size_t, fmi3Float32 *, size_t);
typedef fmi3Status (*GetInt32)(fmi3Instance, const fmi3ValueReference *, size_t, fmi3Int32 *, size_t);
typedef fmi3Status (*SetInt32)(fmi3Instance, const fmi3ValueReference *, size_t, const fmi3Int32 *, size_t);
typedef fmi3Status (*GetBoolean)(fmi3Instance, const fmi3ValueReference *, size_t, fmi3Boolean *, size_t);
typedef fmi3Status (*GetFMUState)(fmi3Instance, fmi3FMUState *);
typedef fmi3Status (*SetFMUState)(fmi3Instance, fmi3FMUState);
typedef fmi3Status (*FreeFMUState)(fmi3Instance, fmi3FMUState *);
typedef fmi3Status (*SerializedSize)(fmi3Instance, fmi3FMUState, size_t *);
typedef fmi3Status (*Serialize)(fmi3Instance, fmi3FMUState, fmi3Byte *, size_t);
typedef fmi3Status (*Deserialize)(fmi3Instance, const fmi3Byte *, size_t, fmi3FMUState *);
typedef fmi3Status (*UpdateDiscreteStates)(fmi3Instance, fmi3Boolean *, fmi3Boolean *, fmi3Boolean *, fmi3Boolean *,
                                           fmi3Boolean *, fmi3Float64 *);
typedef fmi3Status (*DoStep)(fmi3Instance, fmi3Float64, fmi3Float64, fmi3Boolean, fmi3Boolean *, fmi3Boolean *,
                             fmi3Boolean *, fmi3Float64 *);

static struct {
    InstantiateCS instantiate;
    InstantiateME instantiate_me;
    InstantiateSE instantiate_se;
    FreeInstance free_instance;
    EnterInit enter_init;
    Mode exit_init, enter_event, enter_step, terminate, reset;
    GetFloat64 get_real;
    SetFloat64 set_real;
    GetFloat32 get_float32;
    GetInt32 get_integer;
    SetInt32 set_integer;
    GetBoolean get_boolean;
    GetFMUState get_state;
    SetFMUState set_state;
    FreeFMUState free_state;
    SerializedSize state_size;
    Serialize serialize;
    Deserialize deserialize;
    UpdateDiscreteStates update;
    DoStep do_step;
} F;

static const char *TOKEN; /* argv[3], modelDescription.xml's instantiationToken */
static char last_message[2048];

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
    (void)env;
    snprintf(last_message, sizeof last_message, "%s", message ? message : "");
    fprintf(stderr, "[%d %s] %s\n", (int)status, category ? category : "?", last_message);
}

/* value references (the FMI 2.0 ones: the same table) */
enum { ROLL = 0, ROLL_RATE = 2, WIND_SPEED = 9, WIND_DIRECTION = 10, FRICTION = 12, MODEL_MODE = 50 };
static const fmi3ValueReference REAL_OUT[] = {24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 40, 43, 44, 45};
static const fmi3ValueReference BOOL_OUT[] = {39, 41, 46};
static const fmi3ValueReference INT_OUT[] = {42, 47};
static const fmi3ValueReference DYN_OUT[] = {53, 54, 55, 56};
enum { SLIDE_ACTIVE = 39, LIFTOFF_ACTIVE = 41, STATUS = 47 };
#define N(a) (sizeof(a) / sizeof((a)[0]))

enum { SEA_STATE = 0, SEA_SEED = 3, HEADING_TO_WAVES = 4, WIND_TRUE_SPEED = 6 };
static const fmi3ValueReference SHIP_OUT[] = {8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18};

static const double PI = 3.14159265358979323846;
static const double H = 0.1;
static const int STEPS = 400;
static const int SAVE_AT = 200;
static const int REPEAT = 30;
static const double WIND = 30 * 1852.0 / 3600;
static int DYNAMIC = 0;

static void fail(const char *what, fmi3Status s) {
    fprintf(stderr, "harness3: %s answered %d (%s)\n", what, (int)s, last_message);
    exit(1);
}
#define CHECK(call)                        \
    do {                                   \
        fmi3Status s_ = (call);            \
        if (s_ != fmi3OK) fail(#call, s_); \
    } while (0)

static void print_outputs(fmi3Instance c, const char *label, double t) {
    fmi3Float64 r[N(REAL_OUT)];
    fmi3Boolean b[N(BOOL_OUT)];
    fmi3Int32 i[N(INT_OUT)];
    CHECK(F.get_real(c, REAL_OUT, N(REAL_OUT), r, N(REAL_OUT)));
    CHECK(F.get_boolean(c, BOOL_OUT, N(BOOL_OUT), b, N(BOOL_OUT)));
    CHECK(F.get_integer(c, INT_OUT, N(INT_OUT), i, N(INT_OUT)));
    printf("%s %.17g", label, t);
    for (size_t k = 0; k < N(REAL_OUT); k++) printf(" %.17g", r[k]);
    if (DYNAMIC) {
        fmi3Float64 d[N(DYN_OUT)];
        CHECK(F.get_real(c, DYN_OUT, N(DYN_OUT), d, N(DYN_OUT)));
        for (size_t k = 0; k < N(DYN_OUT); k++) printf(" %.17g", d[k]);
    }
    for (size_t k = 0; k < N(BOOL_OUT); k++) printf(" %d", (int)b[k]);
    for (size_t k = 0; k < N(INT_OUT); k++) printf(" %d", i[k]);
    printf("\n");
}

/* One full step from t of H (no early return allowed in these instances). */
static void do_step(fmi3Instance c, double t, double h) {
    fmi3Boolean event = 0, terminate = 0, early = 0;
    fmi3Float64 last = 0;
    CHECK(F.do_step(c, t, h, 1, &event, &terminate, &early, &last));
    if (early || terminate) {
        fprintf(stderr, "harness3: a step from %g returned early (%d) or asked to terminate (%d)\n", t, early, terminate);
        exit(1);
    }
}

static void step(fmi3Instance c, int k, const char *label) {
    double t = k * H;
    const fmi3ValueReference vr[] = {ROLL, ROLL_RATE, WIND_SPEED, WIND_DIRECTION};
    const fmi3Float64 v[] = {t * PI / 180, PI / 180, WIND, PI / 2};
    CHECK(F.set_real(c, vr, N(vr), v, N(v)));
    do_step(c, t, H);
    print_outputs(c, label, t + H);
}

static fmi3Instance instantiate(const char *name, const char *resources, int event_mode, int early_return) {
    fmi3Instance c = F.instantiate(name, TOKEN, resources, 0, 0, event_mode, early_return, NULL, 0, NULL, logger, NULL);
    if (!c) {
        fprintf(stderr, "harness3: fmi3InstantiateCoSimulation(%s) returned NULL: %s\n", resources, last_message);
        exit(1);
    }
    return c;
}

static int finish(fmi3Instance c, fmi3Instance c2) {
    CHECK(F.terminate(c));
    CHECK(F.terminate(c2));
    F.free_instance(c);
    F.free_instance(c2);
    printf("done\n");
    return 0;
}

static void move_state(fmi3Instance c, fmi3FMUState *saved, fmi3Instance c2) {
    size_t size = 0;
    CHECK(F.state_size(c, *saved, &size));
    fmi3Byte *bytes = malloc(size);
    CHECK(F.serialize(c, *saved, bytes, size));
    CHECK(F.free_state(c, saved));
    printf("serialized %zu\n", size);
    fmi3FMUState copy = NULL;
    CHECK(F.deserialize(c2, bytes, size, &copy));
    CHECK(F.set_state(c2, copy));
    CHECK(F.free_state(c2, &copy));
    free(bytes);
}

static void initialize(fmi3Instance c, double friction) {
    CHECK(F.enter_init(c, 0, 0.0, 0.0, 0, 0.0));
    const fmi3ValueReference vr[] = {FRICTION};
    const fmi3Float64 v[] = {friction};
    CHECK(F.set_real(c, vr, 1, v, 1));
    if (DYNAMIC) {
        const fmi3ValueReference mode[] = {MODEL_MODE};
        const fmi3Int32 two = 2;
        CHECK(F.set_integer(c, mode, 1, &two, 1));
    }
    CHECK(F.exit_init(c));
}

static int run(const char *resources) {
    fmi3Instance c = instantiate("harness", resources, 0, 0);
    initialize(c, 0.5);
    print_outputs(c, "init", 0.0);
    fmi3FMUState saved = NULL;
    for (int k = 0; k < STEPS; k++) {
        if (k == SAVE_AT) CHECK(F.get_state(c, &saved));
        step(c, k, "ramp");
    }
    CHECK(F.set_state(c, saved));
    for (int k = SAVE_AT; k < SAVE_AT + REPEAT; k++) step(c, k, "restored");
    fmi3Instance c2 = instantiate("harness-2", resources, 0, 0);
    initialize(c2, 0.5);
    move_state(c, &saved, c2);
    for (int k = SAVE_AT; k < SAVE_AT + REPEAT; k++) step(c2, k, "deserialized");
    return finish(c, c2);
}

/* The event round trip of a master that uses Event Mode. */
static void handle_event(fmi3Instance c) {
    fmi3Boolean need = 1, terminate = 0, nominals = 0, values = 0, next_defined = 0;
    fmi3Float64 next = 0;
    CHECK(F.enter_event(c));
    CHECK(F.update(c, &need, &terminate, &nominals, &values, &next_defined, &next));
    if (need || terminate || next_defined) {
        fprintf(stderr, "harness3: fmi3UpdateDiscreteStates asked for more (%d %d %d)\n", need, terminate, next_defined);
        exit(1);
    }
    CHECK(F.enter_step(c));
}

static int events(const char *resources) {
    DYNAMIC = 1;
    fmi3Instance c = instantiate("events", resources, 1, 1);
    initialize(c, 0.3);
    /* eventModeUsed: fmi3ExitInitializationMode leaves the instance in Event Mode */
    fmi3Boolean need = 1, terminate = 0, nominals = 0, values = 0, next_defined = 0;
    fmi3Float64 next = 0;
    CHECK(F.update(c, &need, &terminate, &nominals, &values, &next_defined, &next));
    CHECK(F.enter_step(c));
    print_outputs(c, "init", 0.0);
    double t = 0.0;
    int k = 0;
    while (t < 20.0 - 1e-9) {
        double grid = (k + 1) * H;
        const fmi3ValueReference vr[] = {ROLL, ROLL_RATE};
        const fmi3Float64 v[] = {t * PI / 180, PI / 180};
        CHECK(F.set_real(c, vr, N(vr), v, N(v)));
        fmi3Boolean event = 0, early = 0;
        fmi3Float64 last = 0;
        CHECK(F.do_step(c, t, grid - t, 1, &event, &terminate, &early, &last));
        if (early) {
            fmi3Int32 status = 0;
            fmi3Boolean flags[2];
            const fmi3ValueReference st[] = {STATUS}, fl[] = {SLIDE_ACTIVE, LIFTOFF_ACTIVE};
            CHECK(F.get_integer(c, st, 1, &status, 1));
            CHECK(F.get_boolean(c, fl, 2, flags, 2));
            printf("early %.17g %d %d %d\n", last, status, (int)flags[0], (int)flags[1]);
            t = last;
        } else {
            t = grid;
            k++;
        }
        if (event) handle_event(c);
        print_outputs(c, "dynamic", t);
    }
    CHECK(F.terminate(c));
    F.free_instance(c);
    printf("done\n");
    return 0;
}

static void print_ship(fmi3Instance c, const char *label, double t) {
    fmi3Float64 r[N(SHIP_OUT)];
    CHECK(F.get_real(c, SHIP_OUT, N(SHIP_OUT), r, N(SHIP_OUT)));
    printf("%s %.17g", label, t);
    for (size_t k = 0; k < N(SHIP_OUT); k++) printf(" %.17g", r[k]);
    printf("\n");
}

static fmi3Instance ship_ready(const char *name, const char *resources, int sea_state, int seed, double heading) {
    fmi3Instance c = instantiate(name, resources, 0, 0);
    const fmi3ValueReference ivr[] = {SEA_STATE, SEA_SEED};
    const fmi3Int32 iv[] = {sea_state, seed};
    const fmi3ValueReference rvr[] = {HEADING_TO_WAVES, WIND_TRUE_SPEED};
    const fmi3Float64 rv[] = {heading, 10.0};
    CHECK(F.set_integer(c, ivr, N(ivr), iv, N(iv)));
    CHECK(F.set_real(c, rvr, N(rvr), rv, N(rv)));
    CHECK(F.enter_init(c, 0, 0.0, 0.0, 0, 0.0));
    CHECK(F.exit_init(c));
    return c;
}

static int ship_run(const char *resources) {
    enum { SHIP_STEPS = 600, SHIP_SAVE = 300, SHIP_REPEAT = 20 };
    fmi3Instance c = ship_ready("ship", resources, 6, 3, PI / 3);
    print_ship(c, "init", 0.0);
    fmi3FMUState saved = NULL;
    for (int k = 0; k < SHIP_STEPS; k++) {
        if (k == SHIP_SAVE) CHECK(F.get_state(c, &saved));
        do_step(c, k * H, H);
        print_ship(c, "ship", (k + 1) * H);
    }
    CHECK(F.set_state(c, saved));
    for (int k = SHIP_SAVE; k < SHIP_SAVE + SHIP_REPEAT; k++) {
        do_step(c, k * H, H);
        print_ship(c, "restored", (k + 1) * H);
    }
    fmi3Instance c2 = ship_ready("ship-2", resources, 3, 1, 0.0);
    move_state(c, &saved, c2);
    for (int k = SHIP_SAVE; k < SHIP_SAVE + SHIP_REPEAT; k++) {
        do_step(c2, k * H, H);
        print_ship(c2, "deserialized", (k + 1) * H);
    }
    return finish(c, c2);
}

static void report(const char *name, int status) {
    printf("misuse %s %d %s\n", name, status, last_message);
    last_message[0] = 0;
}

static int misuse(const char *resources) {
    fmi3Instance c = F.instantiate_me("misuse", TOKEN, resources, 0, 0, NULL, logger);
    report("model_exchange", c == NULL ? -1 : 0);
    c = F.instantiate_se("misuse", TOKEN, resources, 0, 0, NULL, logger, NULL, NULL, NULL);
    report("scheduled_execution", c == NULL ? -1 : 0);
    c = F.instantiate("misuse", "{00000000-0000-0000-0000-000000000000}", resources, 0, 0, 0, 0, NULL, 0, NULL, logger,
                      NULL);
    report("wrong_token", c == NULL ? -1 : 0);

    fmi3Boolean event = 0, terminate = 0, early = 0;
    fmi3Float64 last = 0;
    c = instantiate("misuse", resources, 0, 0);
    report("step_before_initialization", F.do_step(c, 0.0, H, 1, &event, &terminate, &early, &last));
    F.free_instance(c);

    c = instantiate("misuse", resources, 0, 0);
    initialize(c, 0.5);
    const fmi3ValueReference roll[] = {ROLL};
    fmi3Float32 f = 0;
    report("float32_get", F.get_float32(c, roll, 1, &f, 1));
    F.free_instance(c);

    c = instantiate("misuse", resources, 0, 0);
    initialize(c, 0.5);
    fmi3Float64 two[2] = {0, 0};
    report("array_length", F.get_real(c, roll, 1, two, 2));
    F.free_instance(c);

    c = instantiate("misuse", resources, 0, 0);
    initialize(c, 0.5);
    report("event_mode_not_used", F.enter_event(c));
    F.free_instance(c);

    c = instantiate("misuse", resources, 0, 0);
    initialize(c, 0.5);
    report("null_out_pointer", F.do_step(c, 0.0, H, 1, NULL, &terminate, &early, &last));
    F.free_instance(c);
    printf("done\n");
    return 0;
}

#define LOAD(field, name)                                                       \
    do {                                                                        \
        *(void **)&F.field = lib_sym(lib, name);                                \
        if (!F.field) {                                                         \
            fprintf(stderr, "harness3: %s not exported by %s\n", name, argv[1]); \
            return 1;                                                           \
        }                                                                       \
    } while (0)

int main(int argc, char **argv) {
    static const char *const MODES[] = {"run", "events", "ship-run", "misuse"};
    int mode = -1;
    for (int k = 0; argc == 5 && k < (int)N(MODES); k++)
        if (strcmp(argv[4], MODES[k]) == 0) mode = k;
    if (mode < 0) {
        fprintf(stderr, "usage: %s FMU-BINARY RESOURCE-PATH TOKEN run|events|ship-run|misuse\n", argv[0]);
        return 2;
    }
    TOKEN = argv[3];
    lib_t lib = lib_open(argv[1]);
    if (!lib) {
        fprintf(stderr, "harness3: cannot load %s: %s\n", argv[1], lib_error());
        return 1;
    }
    LOAD(instantiate, "fmi3InstantiateCoSimulation");
    LOAD(instantiate_me, "fmi3InstantiateModelExchange");
    LOAD(instantiate_se, "fmi3InstantiateScheduledExecution");
    LOAD(free_instance, "fmi3FreeInstance");
    LOAD(enter_init, "fmi3EnterInitializationMode");
    LOAD(exit_init, "fmi3ExitInitializationMode");
    LOAD(enter_event, "fmi3EnterEventMode");
    LOAD(enter_step, "fmi3EnterStepMode");
    LOAD(terminate, "fmi3Terminate");
    LOAD(reset, "fmi3Reset");
    LOAD(get_real, "fmi3GetFloat64");
    LOAD(set_real, "fmi3SetFloat64");
    LOAD(get_float32, "fmi3GetFloat32");
    LOAD(get_integer, "fmi3GetInt32");
    LOAD(set_integer, "fmi3SetInt32");
    LOAD(get_boolean, "fmi3GetBoolean");
    LOAD(get_state, "fmi3GetFMUState");
    LOAD(set_state, "fmi3SetFMUState");
    LOAD(free_state, "fmi3FreeFMUState");
    LOAD(state_size, "fmi3SerializedFMUStateSize");
    LOAD(serialize, "fmi3SerializeFMUState");
    LOAD(deserialize, "fmi3DeserializeFMUState");
    LOAD(update, "fmi3UpdateDiscreteStates");
    LOAD(do_step, "fmi3DoStep");
    setvbuf(stdout, NULL, _IOFBF, 1 << 16);
    int (*const scenario[])(const char *) = {run, events, ship_run, misuse};
    int rc = scenario[mode](argv[2]);
    fflush(stdout);
    lib_close(lib);
    return rc;
}
