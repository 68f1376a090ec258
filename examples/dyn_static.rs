use helideck::model::*;
fn main() {
    let ac = Aircraft::sh2f();
    let mut cfg = Config::reference(ac.friction_efficiency);
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    cfg.friction = a[0];
    let deck = DeckState {
        roll_rad: a[2].to_radians(),
        wind_speed_mps: a[1] * 0.514444,
        wind_direction_rad: 90f64.to_radians(),
        ..Default::default()
    };
    let params = DynamicParams { step_s: 0.002, sink_rate_mps: 0.0 };
    let qs = assess(&ac, &cfg, &deck);
    let plant = Plant::new(&ac, &cfg, &deck);
    let mut st = plant.start(&ac, &cfg, &deck, &params);
    let r0 = plant.report(&ac, &st);
    for _ in 0..200 {
        plant.advance(&mut st, 0.1, 0.002).unwrap();
    }
    let r = plant.report(&ac, &st);
    let w = ac.weight_n;
    for i in 0..3 {
        println!(
            "gear {i}: qs {:?} start {:?} dyn {:?}",
            (qs.equilibrium.gear_force_n[i] / w).as_slice(),
            (r0.gear_force_n[i] / w).as_slice(),
            (r.gear_force_n[i] / w).as_slice()
        );
    }
    println!("qs u {:?} r {:?}", qs.equilibrium.displacement_m.as_slice(), qs.equilibrium.rotation_rad.as_slice());
    println!(
        "dyn u {:?} rpy {:?} v {:?} slip {:b}",
        r.displacement_m.as_slice(),
        r.attitude_rpy_rad.as_slice(),
        r.velocity_mps.as_slice(),
        r.slipping
    );
    println!("load qs {:?}", (qs.equilibrium.load_n / w).as_slice());
}
