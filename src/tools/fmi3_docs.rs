//! `documentation/index.html` of the FMI 3.0 FMUs (`helideck package` writes `<stem>-fmi3.fmu` beside each
//! FMI 2.0 FMU): what FMI 3.0 adds to the same model, binary and variables (which events, how precisely
//! located, what the master should do, what is refused). The FMI 2.0 FMU's documentation ships beside it
//! unchanged as `documentation/fmi2.html` (the model, its variables, limits and misuse table).

use helideck::fmi::fmi3::description::{Capabilities3, TIME_VALUE_REFERENCE};
use helideck::models::helideck::dynamic::EVENT_TOLERANCE_S;

use super::fmu_docs::page;

/// The FMI 2.0 FMU's `documentation/index.html`, as it ships in the FMI 3.0 FMU.
pub const FMI2_PAGE: &str = "fmi2.html";

/// Which of the two models a page is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Model {
    Helideck,
    Shipmotion,
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// The binaries line: the FMI 3.0 platform tuples, and the FMI 2.0 folders holding the same files.
fn platform_html(id: &str, glibc: Option<&str>, win64: bool) -> String {
    let glibc = glibc.map(|v| format!(", glibc {v} or newer")).unwrap_or_default();
    let mut s = format!("<code>binaries/x86_64-linux/{id}.so</code> (Linux x86_64{glibc})");
    if win64 {
        s.push_str(&format!(" and <code>binaries/x86_64-windows/{id}.dll</code> (Windows x86_64, 10 or newer)"));
    }
    s.push_str(
        ": byte for byte the FMI 2.0 FMU's <code>binaries/linux64</code> (and <code>win64</code>) file. One binary \
         exports both faces, the fmi2* and the fmi3* functions, over one core.",
    );
    s
}

fn capabilities_html(caps: Capabilities3) -> String {
    let rows = [
        ("canHandleVariableCommunicationStepSize", true),
        ("canGetAndSetFMUState", true),
        ("canSerializeFMUState", true),
        ("hasEventMode", caps.has_event_mode),
        ("mightReturnEarlyFromDoStep", caps.might_return_early_from_do_step),
        ("canReturnEarlyAfterIntermediateUpdate", caps.can_return_early_after_intermediate_update),
        ("providesIntermediateUpdate", caps.provides_intermediate_update),
        ("providesEvaluateDiscreteStates", false),
    ];
    let cells: Vec<String> = rows.iter().map(|(n, v)| format!("<code>{n}=\"{v}\"</code>")).collect();
    cells.join(", ")
}

/// What both FMUs refuse and how the FMU state behaves, as list items.
const REFUSED_HTML: &str = "<li>Model Exchange and Scheduled Execution: <code>fmi3InstantiateModelExchange</code> and \
<code>fmi3InstantiateScheduledExecution</code> return NULL with the reason logged; only Co-Simulation is declared.</li>
<li>Clocks: there are none; the clock functions (<code>fmi3GetClock</code>, <code>fmi3SetClock</code>, \
<code>fmi3GetIntervalDecimal</code>, ...) answer <code>fmi3Error</code> with a logged reason.</li>
<li>Arrays: every variable is a scalar; a get or set whose <code>nValues</code> is not its number of value \
references, and the types no variable has (Float32, the other integer widths, String, Binary), answer \
<code>fmi3Error</code> naming the value reference.</li>
<li>Directional and adjoint derivatives, and the Model Exchange functions: <code>fmi3Error</code> with a logged \
reason.</li>
<li>FMU state: <code>fmi3GetFMUState</code>, <code>fmi3SetFMUState</code>, <code>fmi3SerializeFMUState</code> and \
<code>fmi3DeSerializeFMUState</code> as in FMI 2.0; a state serialized by the FMI 2.0 face is refused by the FMI 3.0 \
face (and the other way round) with the reason.</li>";

/// The FMI 3.0 FMU's `documentation/index.html` of `model`, its model identifier `id`, instantiation token
/// `token` and capabilities `caps`, for a binary needing `glibc` (when known), with `binaries/x86_64-windows`
/// when `win64`.
pub fn index_html(
    model: Model,
    id: &str,
    model_name: &str,
    token: &str,
    caps: Capabilities3,
    glibc: Option<&str>,
    win64: bool,
) -> String {
    let name = escape(model_name);
    let common = format!(
        r#"<p>The same model as the FMI 2.0 FMU <code>{id}.fmu</code> beside this one, from the same binary and the same
variable table, behind the FMI 3.0 Co-Simulation interface. The model, its variables, limits and behaviour under
misuse are in <a href="{FMI2_PAGE}">{FMI2_PAGE}</a> (the FMI 2.0 FMU's documentation, unchanged: read its fmi2*
names as the FMI 3.0 functions of the same role, fmi2Real as Float64, fmi2Integer as Int32).</p>

<h2>Model description</h2>
<ul>
<li>Written from the FMI 2.0 description's variable table: the same names and value references, causality,
variability, initial, start, range, units and display units; the types in FMI 3.0's names (Real: Float64, Integer:
Int32, Boolean: Boolean).</li>
<li>The independent variable <code>time</code> (Float64, value reference {TIME_VALUE_REFERENCE}), which FMI 2.0
does not declare.</li>
<li><code>instantiationToken</code> = the FMI 2.0 GUID, as is: <code>{token}</code>.</li>
<li>ModelStructure: every output as <code>&lt;Output&gt;</code> and the initial unknowns as
<code>&lt;InitialUnknown&gt;</code>, by value reference, without dependencies (each depends on every input and
parameter), as in FMI 2.0.</li>
<li>Capabilities: {caps}.</li>
</ul>
"#,
        caps = capabilities_html(caps),
    );
    let semantics = match model {
        Model::Helideck => format!(
            r#"<h2>Events</h2>
<p>An event is a change of <code>slide.active</code>, <code>liftoff.active</code> or <code>status</code>, or a
lashing breaking.</p>
<ul>
<li>Dynamic mode (<code>model.mode</code> = 2): the FMU compares the event flags after each internal step
(<code>dynamic.stepSize</code>) and locates the first change inside the internal step where it happens, by
bisection on that step: each trial restores the state at the communication step's start and re-integrates to
the trial time, until the event time is bracketed to within {tolerance:e} s (the accuracy promised is 1e-6 s); the step
ends at the bracket's upper end, with the state integrated there, so the flags have changed at the reported time
and a run continued from it is the run whose communication points include that time, bit for bit. With
<code>ship.differentiateAngles</code> the rates are differences over the whole step, so such a step is never cut:
its events fall on its end.
<ul>
<li>With <code>earlyReturnAllowed = true</code>: <code>fmi3DoStep</code> returns <code>earlyReturn = true</code>
and <code>lastSuccessfulTime</code> = the event time, the outputs at that time. The master should continue from
there: the next <code>fmi3DoStep</code>'s <code>currentCommunicationPoint</code> is
<code>lastSuccessfulTime</code> (after exchanging values there, or after Event Mode). An event is reported once:
the step that starts at it does not return again at the same instant.</li>
<li>With <code>eventModeUsed = true</code> (<code>fmi3InstantiateCoSimulation</code>): <code>eventHandlingNeeded =
true</code> at the early return, or at the step's end when early return is not allowed. The master then calls
<code>fmi3EnterEventMode</code>, <code>fmi3UpdateDiscreteStates</code> (nothing further to update:
<code>discreteStatesNeedUpdate</code>, <code>terminateSimulation</code> and <code>nextEventTimeDefined</code>
false) and <code>fmi3EnterStepMode</code>, as the standard says.</li>
<li>With neither: the step runs to its end, as through FMI 2.0 (an event is seen at the step's end).</li>
</ul></li>
<li>Quasi-steady mode (<code>model.mode</code> = 1): the inputs are held over a step and the outputs are the
equilibrium at its end, so events fall on communication points: with <code>eventModeUsed</code>,
<code>eventHandlingNeeded = true</code> at the step's end when a flag changed; never an early return. The outputs
equal the FMI 2.0 FMU's bit for bit for the same call sequence.</li>
</ul>

<h2>Intermediate update</h2>
<p>When the importer passes an <code>intermediateUpdate</code> callback, the FMU calls it at every located event
and at the end of every internal step, with <code>intermediateStepFinished = true</code> and <code>canReturnEarly =
true</code>. An <code>earlyReturnRequested</code> with an <code>earlyReturnTime</code> inside the step ends the
step there (the internal step cut at that time): <code>earlyReturn = true</code>, <code>lastSuccessfulTime</code>
= that time.</p>
"#,
            tolerance = EVENT_TOLERANCE_S
        ),
        Model::Shipmotion => r#"<h2>Events</h2>
<p>None: the outputs are a sampled record (the sample at each communication point), with no discrete state.
A step never returns early (<code>mightReturnEarlyFromDoStep="false"</code>), calls no intermediate update and
never sets <code>eventHandlingNeeded</code>. It accepts Event Mode (<code>hasEventMode="true"</code>): a master
that runs its system with <code>eventModeUsed = true</code> (for helideck's events) may take this FMU through
<code>fmi3EnterEventMode</code>, <code>fmi3UpdateDiscreteStates</code> (nothing to update) and
<code>fmi3EnterStepMode</code> at the same times. The outputs equal the FMI 2.0 FMU's bit for bit for the same
call sequence.</p>
"#
        .to_string(),
    };
    let body = format!(
        r#"<h1>{name}: FMI 3.0 Co-Simulation</h1>
{common}
{semantics}
<h2>What is refused</h2>
<ul>
{REFUSED_HTML}
</ul>

<h2>Binaries</h2>
<p>{platform}</p>
"#,
        platform = platform_html(id, glibc, win64),
    );
    page(&format!("{id} FMU (FMI 3.0)"), &body)
}
