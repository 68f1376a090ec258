//! Aircraft files of other layouts for the tests (issue 19): the NH90 file's mass, inertia, rotor and
//! fuselage with its gear replaced: a four-wheel file (castoring or braked noses), the same with the NH90's
//! stiffnesses, two skids as six braked points, and a castoring-nose tricycle.

use helideck::models::helideck::Aircraft;

pub const NH90: &str = helideck::models::helideck::NH90_TOML;

/// The NH90 file (its mass, inertia, rotor and fuselage) with its weight, gear and lashings replaced.
pub fn schema2(gears: &str, weight_n: f64) -> String {
    let start = NH90.find("[[gear]]").unwrap();
    let end = NH90.find("[friction]").unwrap();
    let head = &NH90[..start];
    let w0 = head.find("weight = { value = ").unwrap() + "weight = { value = ".len();
    let w1 = w0 + head[w0..].find(',').unwrap();
    format!("{}{weight_n:.1}{}{gears}\n{}", &head[..w0], &head[w1..start], &NH90[end..])
}

pub fn gear(name: &str, p: [f64; 3], k: [f64; 3], tyre: &str) -> String {
    format!(
        "[[gear]]\nname = \"{name}\"\nposition = {{ value = [{}, {}, {}], unit = \"m\", origin = \"test\" }}\n\
         stiffness = {{ value = [{}, {}, {}], unit = \"N/m\", origin = \"test\" }}\ntyre = \"{tyre}\"\n",
        p[0], p[1], p[2], k[0], k[1], k[2]
    )
}

pub fn load(text: &str) -> Aircraft {
    Aircraft::from_toml_str(text).unwrap_or_else(|e| panic!("{e}"))
}

pub const WEIGHT_N: f64 = 70_000.0;
pub const H_M: f64 = 1.5;

/// The issue's four-wheel file: a nose pair at x = 2.6, y = -+0.7, braked mains at x = -1.4, y = -+1.5,
/// h = 1.5 m, W = 70 kN. Stiffnesses scaled as the NH90 file's (src/models/helideck/data/nh90.toml): the lever rule
/// gives each nose 12,250 N and each main 22,750 N; kz = preload / 0.09591 m (nose) and / 0.19278 m (main),
/// tyre stiffness the SH-2F's per newton of preload (tail 262,690.3 N/m per 11,758 N, mains 525,380.5 N/m per
/// 22,590 N).
pub fn four_wheel_text(nose: &str) -> String {
    let kn = if nose == "braked" { [273_683.0, 273_683.0, 127_724.0] } else { [0.0, 273_683.0, 127_724.0] };
    four_wheel_with(nose, kn, [529_102.0, 529_102.0, 118_010.0])
}

/// The same four-wheel geometry with the NH90 file's own stiffnesses on each point (nose and main gear as
/// given there): the stiffer noses take more than the lever rule's share in roll, and the uphill nose lifts
/// first.
pub fn four_wheel_nh90_text() -> String {
    four_wheel_with("castoring", [0.0, 622_562.0, 290_528.9], [884_777.2, 884_777.2, 197_340.3])
}

pub fn four_wheel_with(nose: &str, kn: [f64; 3], km: [f64; 3]) -> String {
    let g = [
        gear("nose_r", [2.6, -0.7, -H_M], kn, nose),
        gear("nose_l", [2.6, 0.7, -H_M], kn, nose),
        gear("main_r", [-1.4, -1.5, -H_M], km, "braked"),
        gear("main_l", [-1.4, 1.5, -H_M], km, "braked"),
    ]
    .concat();
    schema2(&g, WEIGHT_N)
}

/// Two skids at y = -+1.2 m as three braked points each, at x = 1.5, 0, -1.5 m; h = 1.5 m, W = 70 kN, each
/// point 11,667 N: kz = 233,333 N/m (0.05 m static deflection, a skid cross tube's order), in-plane 5e5 N/m.
pub fn skids_text() -> String {
    let k = [5e5, 5e5, 233_333.0];
    let mut g = String::new();
    for (side, y) in [("r", -1.2), ("l", 1.2)] {
        for (pos, x) in [("fwd", 1.5), ("mid", 0.0), ("aft", -1.5)] {
            g += &gear(&format!("{pos}_{side}"), [x, y, -H_M], k, "braked");
        }
    }
    schema2(&g, WEIGHT_N)
}

/// A nose-wheel tricycle of a user's own: castoring nose at x = 3.5 m, braked mains at x = -0.9 m,
/// y = -+1.4 m, h = 1.6 m, W = 60 kN; stiffnesses as the NH90 file's per newton of preload.
pub fn tricycle_text() -> String {
    let g = [
        gear("nose", [3.5, 0.0, -1.6], [0.0, 350_000.0, 160_000.0], "castoring"),
        gear("right", [-0.9, -1.4, -1.6], [700_000.0, 700_000.0, 160_000.0], "braked"),
        gear("left", [-0.9, 1.4, -1.6], [700_000.0, 700_000.0, 160_000.0], "braked"),
    ]
    .concat();
    schema2(&g, 60_000.0)
}
