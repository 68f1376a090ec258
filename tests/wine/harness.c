/* The helideck and shipmotion FMUs through their FMI 2.0 C ABI, the way an importer drives them: one
 * source for both binaries of both FMUs.
 *
 *   Linux:   gcc -O1 -o harness tests/wine/harness.c -ldl
 *            ./harness UNZIPPED/binaries/linux64/helideck.so file:///UNZIPPED/resources GUID run|misuse
 *   Windows: x86_64-w64-mingw32-gcc -O1 -o harness.exe tests/wine/harness.c
 *            wine harness.exe Z:\UNZIPPED\binaries\win64\helideck.dll file:///Z:/UNZIPPED/resources GUID run|misuse
 *   shipmotion: the same with .../shipmotion.so or .dll, its GUID and ship-run|ship-misuse
 *
 * `run`: instantiate, setup, initialize, a deck roll ramp (1 deg/s) in a 30 kt port-beam wind, with the
 * FMU state got at t = 20 s, the ramp continued, the state set back and the same steps repeated, the state
 * serialized, deserialized into a second instance and stepped there; terminate, free. Every output after
 * every step is printed as `label t value...` with %.17g, so that the two platforms' lines can be compared
 * number by number (tests/python/test_win64.py).
 * `dynamic-run`: the same in the dynamic mode (model.mode = 2), helo.vx/vy/vz and slide.distance added.
 * `misuse`: the rows of docs/FMU.md's misuse table that need no Python, one fresh instance each, printed
 * as `misuse NAME STATUS LAST-LOGGED-MESSAGE`.
 * `ship-run`: the shipmotion FMU in sea state 6, heading to the waves 60 deg (from the port quarter),
 * seed 3, a 10 m/s true wind: 60 s of 0.1 s steps, the state got at 30 s and set back, serialized into a
 * second instance (of other parameters), the outputs printed like `run`'s. `ship-misuse`: the shipmotion rows of docs/FMU.md's misuse table.
 * The FMI 2.0 types are declared here from the standard's text (fmi2TypesPlatform.h, fmi2FunctionTypes.h).
 */
#include <math.h>
#include <stdarg.h>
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

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef struct {
    void (*logger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions *,
                                     fmi2Boolean, fmi2Boolean);
typedef void (*FreeInstance)(fmi2Component);
typedef fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
typedef fmi2Status (*Mode)(fmi2Component);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
typedef fmi2Status (*GetInteger)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Integer *);
typedef fmi2Status (*SetInteger)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Integer *);
typedef fmi2Status (*GetBoolean)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Boolean *);
typedef fmi2Status (*GetFMUstate)(fmi2Component, fmi2FMUstate *);
typedef fmi2Status (*SetFMUstate)(fmi2Component, fmi2FMUstate);
typedef fmi2Status (*FreeFMUstate)(fmi2Component, fmi2FMUstate *);
typedef fmi2Status (*SerializedFMUstateSize)(fmi2Component, fmi2FMUstate, size_t *);
typedef fmi2Status (*SerializeFMUstate)(fmi2Component, fmi2FMUstate, fmi2Byte *, size_t);
typedef fmi2Status (*DeSerializeFMUstate)(fmi2Component, const fmi2Byte *, size_t, fmi2FMUstate *);
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);

static struct {
    Instantiate instantiate;
    FreeInstance free_instance;
    SetupExperiment setup;
    Mode enter_init, exit_init, terminate, reset;
    GetReal get_real;
    SetReal set_real;
    GetInteger get_integer;
    SetInteger set_integer;
    GetBoolean get_boolean;
    GetFMUstate get_state;
    SetFMUstate set_state;
    FreeFMUstate free_state;
    SerializedFMUstateSize state_size;
    SerializeFMUstate serialize;
    DeSerializeFMUstate deserialize;
    DoStep do_step;
} F;

static const char *FMU_GUID; /* argv[3], modelDescription.xml's guid */
static char last_message[2048];

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env;
    va_list ap;
    va_start(ap, message);
    vsnprintf(last_message, sizeof last_message, message, ap);
    va_end(ap);
    fprintf(stderr, "[%s %d %s] %s\n", name ? name : "?", (int)status, category ? category : "?", last_message);
}

static const fmi2CallbackFunctions CALLBACKS = {logger, calloc, free, NULL, NULL};

/* value references (modelDescription.xml) */
enum { ROLL = 0, ROLL_RATE = 2, WIND_SPEED = 9, WIND_DIRECTION = 10, FRICTION = 12, ROTOR_STATE = 16, MODEL_MODE = 50 };
static const fmi2ValueReference REAL_OUT[] = {24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 40, 43, 44, 45};
static const fmi2ValueReference BOOL_OUT[] = {39, 41, 46};
static const fmi2ValueReference INT_OUT[] = {42, 47};
/* the dynamic mode's own outputs: helo.vx, helo.vy, helo.vz, slide.distance */
static const fmi2ValueReference DYN_OUT[] = {53, 54, 55, 56};
/* `dynamic-run`: the `run` scenario with model.mode = 2 */
static int DYNAMIC = 0;
#define N(a) (sizeof(a) / sizeof((a)[0]))

/* shipmotion value references (modelDescription/shipmotion.xml) */
enum { SEA_STATE = 0, SEA_SEED = 3, HEADING_TO_WAVES = 4, SHIP_SPEED = 5, WIND_TRUE_SPEED = 6 };
static const fmi2ValueReference SHIP_OUT[] = {8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18};

static const double PI = 3.14159265358979323846;
static const double H = 0.1;           /* communication step, s */
static const int STEPS = 400;          /* 40 s: the ramp reaches 40 deg */
static const int SAVE_AT = 200;        /* FMU state got here (t = 20 s) */
static const int REPEAT = 30;          /* steps repeated after the state is set back */
static const double WIND = 30 * 1852.0 / 3600; /* 30 kt, m/s */

static void fail(const char *what, fmi2Status s) {
    fprintf(stderr, "harness: %s answered %d (%s)\n", what, (int)s, last_message);
    exit(1);
}
#define CHECK(call)                                  \
    do {                                             \
        fmi2Status s_ = (call);                      \
        if (s_ != fmi2OK) fail(#call, s_);           \
    } while (0)

static void print_outputs(fmi2Component c, const char *label, double t) {
    fmi2Real r[N(REAL_OUT)];
    fmi2Boolean b[N(BOOL_OUT)];
    fmi2Integer i[N(INT_OUT)];
    CHECK(F.get_real(c, REAL_OUT, N(REAL_OUT), r));
    CHECK(F.get_boolean(c, BOOL_OUT, N(BOOL_OUT), b));
    CHECK(F.get_integer(c, INT_OUT, N(INT_OUT), i));
    printf("%s %.17g", label, t);
    for (size_t k = 0; k < N(REAL_OUT); k++) printf(" %.17g", r[k]);
    if (DYNAMIC) {
        fmi2Real d[N(DYN_OUT)];
        CHECK(F.get_real(c, DYN_OUT, N(DYN_OUT), d));
        for (size_t k = 0; k < N(DYN_OUT); k++) printf(" %.17g", d[k]);
    }
    for (size_t k = 0; k < N(BOOL_OUT); k++) printf(" %d", b[k]);
    for (size_t k = 0; k < N(INT_OUT); k++) printf(" %d", i[k]);
    printf("\n");
}

/* the ramp input at the start of step k: roll 1 deg/s, in the wind */
static void step(fmi2Component c, int k, const char *label) {
    double t = k * H;
    const fmi2ValueReference vr[] = {ROLL, ROLL_RATE, WIND_SPEED, WIND_DIRECTION};
    const fmi2Real v[] = {t * PI / 180, PI / 180, WIND, PI / 2};
    CHECK(F.set_real(c, vr, N(vr), v));
    CHECK(F.do_step(c, t, H, 1));
    print_outputs(c, label, t + H);
}

static fmi2Component instantiate(const char *name, const char *uri, int logging) {
    fmi2Component c = F.instantiate(name, fmi2CoSimulation, FMU_GUID, uri, &CALLBACKS, 0, logging);
    if (!c) {
        fprintf(stderr, "harness: fmi2Instantiate(%s) returned NULL: %s\n", uri, last_message);
        exit(1);
    }
    return c;
}

/* The end of a run scenario: both instances terminated and freed. */
static int finish(fmi2Component c, fmi2Component c2) {
    CHECK(F.terminate(c));
    CHECK(F.terminate(c2));
    F.free_instance(c);
    F.free_instance(c2);
    printf("done\n");
    return 0;
}

/* `*saved` (got from c) serialized and freed, then deserialized into c2 and set there, as a master moves
 * a state to another instance; prints the serialized size. */
static void move_state(fmi2Component c, fmi2FMUstate *saved, fmi2Component c2) {
    size_t size = 0;
    CHECK(F.state_size(c, *saved, &size));
    fmi2Byte *bytes = malloc(size);
    CHECK(F.serialize(c, *saved, bytes, size));
    CHECK(F.free_state(c, saved));
    printf("serialized %zu\n", size);
    fmi2FMUstate copy = NULL;
    CHECK(F.deserialize(c2, bytes, size, &copy));
    CHECK(F.set_state(c2, copy));
    CHECK(F.free_state(c2, &copy));
    free(bytes);
}

static void initialize(fmi2Component c) {
    CHECK(F.setup(c, 0, 0.0, 0.0, 0, 0.0));
    CHECK(F.enter_init(c));
    const fmi2ValueReference vr[] = {FRICTION};
    const fmi2Real v[] = {0.5};
    CHECK(F.set_real(c, vr, 1, v));
    if (DYNAMIC) {
        const fmi2ValueReference mode[] = {MODEL_MODE};
        const fmi2Integer two = 2;
        CHECK(F.set_integer(c, mode, 1, &two));
    }
    CHECK(F.exit_init(c));
}

static int run(const char *uri) {
    fmi2Component c = instantiate("harness", uri, 1);
    initialize(c);
    print_outputs(c, "init", 0.0);
    fmi2FMUstate saved = NULL;
    for (int k = 0; k < STEPS; k++) {
        if (k == SAVE_AT) CHECK(F.get_state(c, &saved));
        step(c, k, "ramp");
    }
    /* back to t = 20 s: the same steps again must give the same outputs */
    CHECK(F.set_state(c, saved));
    for (int k = SAVE_AT; k < SAVE_AT + REPEAT; k++) step(c, k, "restored");

    fmi2Component c2 = instantiate("harness-2", uri, 0);
    initialize(c2);
    move_state(c, &saved, c2);
    for (int k = SAVE_AT; k < SAVE_AT + REPEAT; k++) step(c2, k, "deserialized");

    return finish(c, c2);
}

static void report(const char *name, int status) {
    printf("misuse %s %d %s\n", name, status, last_message);
    last_message[0] = 0;
}

/* The rows both FMUs answer alike: junk bytes deserialized into the initialized instance `c` (freed here),
 * and instantiation with a wrong GUID or for Model Exchange. */
static void both_models_misuse(fmi2Component c, const char *uri) {
    fmi2FMUstate s = NULL;
    fmi2Byte junk[64];
    for (int k = 0; k < 64; k++) junk[k] = (fmi2Byte)(k * 37 + 11);
    report("deserialize_junk", F.deserialize(c, junk, sizeof junk, &s));
    F.free_instance(c);
    c = F.instantiate("misuse", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}", uri, &CALLBACKS, 0, 0);
    report("wrong_guid", c == NULL ? -1 : 0);
    c = F.instantiate("misuse", fmi2ModelExchange, FMU_GUID, uri, &CALLBACKS, 0, 0);
    report("model_exchange", c == NULL ? -1 : 0);
}

static fmi2Component ready(const char *uri) {
    fmi2Component c = instantiate("misuse", uri, 0);
    initialize(c);
    return c;
}

static int misuse(const char *uri) {
    const fmi2ValueReference roll[] = {ROLL};
    fmi2Real v = 0, nan = NAN;

    /* NULL instance: no logger to use, the message goes to stderr */
    report("null_instance", F.do_step(NULL, 0.0, H, 1));

    /* fmi2DoStep before fmi2ExitInitializationMode */
    fmi2Component c = instantiate("misuse", uri, 0);
    CHECK(F.setup(c, 0, 0.0, 0.0, 0, 0.0));
    CHECK(F.enter_init(c));
    report("step_in_initialization", F.do_step(c, 0.0, H, 1));
    F.free_instance(c);

    /* fmi2SetupExperiment after initialization */
    c = ready(uri);
    report("setup_after_initialization", F.setup(c, 0, 0.0, 0.0, 0, 0.0));
    F.free_instance(c);

    /* NaN input: refused, the previous value kept */
    c = ready(uri);
    fmi2Real twenty = 20 * PI / 180;
    CHECK(F.set_real(c, roll, 1, &twenty));
    report("nan_input", F.set_real(c, roll, 1, &nan));
    F.get_real(c, roll, 1, &v);
    printf("misuse nan_input_kept %.17g\n", v);
    F.free_instance(c);

    /* negative wind speed */
    c = ready(uri);
    const fmi2ValueReference wind[] = {WIND_SPEED};
    fmi2Real minus = -1;
    report("negative_wind_speed", F.set_real(c, wind, 1, &minus));
    F.free_instance(c);

    /* unknown value reference */
    c = ready(uri);
    const fmi2ValueReference unknown[] = {999};
    report("unknown_value_reference", F.get_real(c, unknown, 1, &v));
    F.free_instance(c);

    /* a value reference of another type */
    c = ready(uri);
    const fmi2ValueReference state[] = {ROTOR_STATE};
    report("wrong_type", F.get_real(c, state, 1, &v));
    F.free_instance(c);

    /* fmi2SetReal on an output */
    c = ready(uri);
    const fmi2ValueReference out[] = {24};
    report("set_output", F.set_real(c, out, 1, &v));
    F.free_instance(c);

    /* NULL vr[] with nvr > 0 */
    c = ready(uri);
    report("null_array", F.get_real(c, NULL, 1, &v));
    F.free_instance(c);

    /* out-of-range parameter */
    c = ready(uri);
    const fmi2ValueReference rotor[] = {ROTOR_STATE};
    const fmi2Integer four = 4;
    report("rotor_state_4", F.set_integer(c, rotor, 1, &four));
    F.free_instance(c);

    /* fmi2DoStep with h <= 0 */
    c = ready(uri);
    report("zero_step", F.do_step(c, 0.0, 0.0, 1));
    F.free_instance(c);

    /* fmi2DoStep whose t does not continue the last step */
    c = ready(uri);
    CHECK(F.do_step(c, 0.0, H, 1));
    report("discontinuous_t", F.do_step(c, 5 * H, H, 1));
    F.free_instance(c);

    /* fmi2DoStep after fmi2Terminate */
    c = ready(uri);
    CHECK(F.terminate(c));
    report("step_after_terminate", F.do_step(c, 0.0, H, 1));
    F.free_instance(c);

    /* corrupted serialized state; instantiation refused: wrong GUID, Model Exchange */
    both_models_misuse(ready(uri), uri);
    /* a non-file or remote resource location */
    c = F.instantiate("misuse", fmi2CoSimulation, FMU_GUID, "http://example.org/resources", &CALLBACKS, 0, 0);
    report("http_resources", c == NULL ? -1 : 0);
    c = F.instantiate("misuse", fmi2CoSimulation, FMU_GUID, NULL, &CALLBACKS, 0, 0);
    report("null_resources", c == NULL ? -1 : 0);
    printf("done\n");
    return 0;
}

static void print_ship(fmi2Component c, const char *label, double t) {
    fmi2Real r[N(SHIP_OUT)];
    CHECK(F.get_real(c, SHIP_OUT, N(SHIP_OUT), r));
    printf("%s %.17g", label, t);
    for (size_t k = 0; k < N(SHIP_OUT); k++) printf(" %.17g", r[k]);
    printf("\n");
}

/* a shipmotion instance with the given seaway, initialized at t = 0 */
static fmi2Component ship_ready(const char *name, const char *uri, int sea_state, int seed, double heading) {
    fmi2Component c = instantiate(name, uri, 0);
    const fmi2ValueReference ivr[] = {SEA_STATE, SEA_SEED};
    const fmi2Integer iv[] = {sea_state, seed};
    const fmi2ValueReference rvr[] = {HEADING_TO_WAVES, WIND_TRUE_SPEED};
    const fmi2Real rv[] = {heading, 10.0};
    CHECK(F.set_integer(c, ivr, N(ivr), iv));
    CHECK(F.set_real(c, rvr, N(rvr), rv));
    CHECK(F.setup(c, 0, 0.0, 0.0, 0, 0.0));
    CHECK(F.enter_init(c));
    CHECK(F.exit_init(c));
    return c;
}

static int ship_run(const char *uri) {
    enum { SHIP_STEPS = 600, SHIP_SAVE = 300, SHIP_REPEAT = 20 };
    fmi2Component c = ship_ready("ship", uri, 6, 3, PI / 3);
    print_ship(c, "init", 0.0);
    fmi2FMUstate saved = NULL;
    for (int k = 0; k < SHIP_STEPS; k++) {
        if (k == SHIP_SAVE) CHECK(F.get_state(c, &saved));
        CHECK(F.do_step(c, k * H, H, 1));
        print_ship(c, "ship", (k + 1) * H);
    }
    CHECK(F.set_state(c, saved));
    for (int k = SHIP_SAVE; k < SHIP_SAVE + SHIP_REPEAT; k++) {
        CHECK(F.do_step(c, k * H, H, 1));
        print_ship(c, "restored", (k + 1) * H);
    }
    /* a second instance of another seaway: the state carries the first one's */
    fmi2Component c2 = ship_ready("ship-2", uri, 3, 1, 0.0);
    move_state(c, &saved, c2);
    for (int k = SHIP_SAVE; k < SHIP_SAVE + SHIP_REPEAT; k++) {
        CHECK(F.do_step(c2, k * H, H, 1));
        print_ship(c2, "deserialized", (k + 1) * H);
    }
    return finish(c, c2);
}

static int ship_misuse(const char *uri) {
    fmi2Real v = 0, nan = NAN;
    const fmi2ValueReference sea[] = {SEA_STATE}, speed[] = {SHIP_SPEED}, wind[] = {WIND_TRUE_SPEED};

    fmi2Component c = instantiate("misuse", uri, 0);
    report("step_before_initialization", F.do_step(c, 0.0, H, 1));
    F.free_instance(c);

    c = instantiate("misuse", uri, 0);
    const fmi2Integer nine = 9, one = 1;
    report("sea_state_9", F.set_integer(c, sea, 1, &nine));
    F.free_instance(c);

    c = instantiate("misuse", uri, 0);
    report("sea_state_1_without_overrides", F.set_integer(c, sea, 1, &one));
    F.free_instance(c);

    c = ship_ready("misuse", uri, 5, 1, PI / 2);
    report("nan_true_wind", F.set_real(c, wind, 1, &nan));
    F.free_instance(c);

    c = ship_ready("misuse", uri, 5, 1, PI / 2);
    const fmi2Real three = 3.0;
    report("fixed_after_initialization", F.set_real(c, speed, 1, &three));
    F.free_instance(c);

    c = ship_ready("misuse", uri, 5, 1, PI / 2);
    const fmi2ValueReference unknown[] = {999}, roll[] = {SHIP_OUT[0]};
    report("unknown_value_reference", F.get_real(c, unknown, 1, &v));
    F.free_instance(c);

    c = ship_ready("misuse", uri, 5, 1, PI / 2);
    report("set_output", F.set_real(c, roll, 1, &v));
    F.free_instance(c);

    c = instantiate("misuse", uri, 0);
    report("start_beyond_time_range", F.setup(c, 0, 0.0, 1e300, 0, 0.0));
    F.free_instance(c);

    both_models_misuse(ship_ready("misuse", uri, 5, 1, PI / 2), uri);
    printf("done\n");
    return 0;
}

#define LOAD(field, name)                                                     \
    do {                                                                      \
        *(void **)&F.field = lib_sym(lib, name);                              \
        if (!F.field) {                                                       \
            fprintf(stderr, "harness: %s not exported by %s\n", name, argv[1]); \
            return 1;                                                         \
        }                                                                     \
    } while (0)

int main(int argc, char **argv) {
    static const char *const MODES[] = {"run", "misuse", "ship-run", "ship-misuse", "dynamic-run"};
    int mode = -1;
    for (int k = 0; argc == 5 && k < (int)N(MODES); k++)
        if (strcmp(argv[4], MODES[k]) == 0) mode = k;
    if (mode < 0) {
        fprintf(stderr, "usage: %s FMU-BINARY RESOURCE-URI GUID run|misuse|dynamic-run|ship-run|ship-misuse\n",
                argv[0]);
        return 2;
    }
    FMU_GUID = argv[3];
    lib_t lib = lib_open(argv[1]);
    if (!lib) {
        fprintf(stderr, "harness: cannot load %s: %s\n", argv[1], lib_error());
        return 1;
    }
    LOAD(instantiate, "fmi2Instantiate");
    LOAD(free_instance, "fmi2FreeInstance");
    LOAD(setup, "fmi2SetupExperiment");
    LOAD(enter_init, "fmi2EnterInitializationMode");
    LOAD(exit_init, "fmi2ExitInitializationMode");
    LOAD(terminate, "fmi2Terminate");
    LOAD(reset, "fmi2Reset");
    LOAD(get_real, "fmi2GetReal");
    LOAD(set_real, "fmi2SetReal");
    LOAD(get_integer, "fmi2GetInteger");
    LOAD(set_integer, "fmi2SetInteger");
    LOAD(get_boolean, "fmi2GetBoolean");
    LOAD(get_state, "fmi2GetFMUstate");
    LOAD(set_state, "fmi2SetFMUstate");
    LOAD(free_state, "fmi2FreeFMUstate");
    LOAD(state_size, "fmi2SerializedFMUstateSize");
    LOAD(serialize, "fmi2SerializeFMUstate");
    LOAD(deserialize, "fmi2DeSerializeFMUstate");
    LOAD(do_step, "fmi2DoStep");
    setvbuf(stdout, NULL, _IOFBF, 1 << 16);
    int (*const scenario[])(const char *) = {run, misuse, ship_run, ship_misuse, run};
    DYNAMIC = mode == 4;
    int rc = scenario[mode](argv[2]);
    fflush(stdout);
    lib_close(lib);
    return rc;
}
