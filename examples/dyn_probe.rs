use helideck::model::*;

fn main() {
    let ac = Aircraft::sh2f();
    let mut cfg = Config::reference(ac.friction_efficiency);
    let args: Vec<String> = std::env::args().collect();
    let mu: f64 = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(0.5);
    let wind: f64 = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(0.0);
    let step: f64 = args.get(3).map(|s| s.parse().unwrap()).unwrap_or(0.002);
    cfg.friction = mu;
    let params = DynamicParams { step_s: step, sink_rate_mps: 0.0 };
    let rate = 0.1f64.to_radians();
    let h = 0.05;
    let deck0 =
        DeckState { wind_speed_mps: wind * 0.514444, wind_direction_rad: 90f64.to_radians(), ..Default::default() };
    let lim = limit_angles(&ac, &cfg, &deck0, None);
    println!("qs slide {:.3} liftoff {:.3}", lim.slide_roll_rad.to_degrees(), lim.liftoff_roll_rad.to_degrees());
    let plant = Plant::new(&ac, &cfg, &deck0);
    println!("step limit {:.4} s", plant.step_limit_s());
    let mut st = plant.start(&ac, &cfg, &deck0, &params);
    let mut t = 0.0;
    let mut first_partial = None;
    let mut onset = None;
    let mut lift = None;
    let mut tip = None;
    let t0 = std::time::Instant::now();
    let mut steps = 0;
    while t < 400.0 {
        let roll = rate * t;
        let deck = DeckState { roll_rad: roll, roll_rate_radps: rate, ..deck0 };
        let plant = Plant::new(&ac, &cfg, &deck);
        plant.advance(&mut st, h, params.step_s).unwrap();
        steps += 1;
        t += h;
        let rep = plant.report(&ac, &st);
        if first_partial.is_none() && rep.slipping != 0 {
            first_partial = Some((roll.to_degrees(), rep.slipping));
        }
        if onset.is_none() && rep.slide_active {
            onset = Some((roll.to_degrees(), rep.displacement_m));
        }
        if lift.is_none() && rep.liftoff_active {
            lift = Some(roll.to_degrees());
        }
        if rep.tipped {
            tip = Some(roll.to_degrees());
            break;
        }
        if rep.slide_distance_m > 1.0 {
            break;
        }
        if (t / h).round() as i64 % 1000 == 0 {
            let e = plant.energy(&st);
            println!(
                "t {t:.1} roll {:.2} u {:?} N {:.0} {:.0} {:.0} slip {:b} fr {:.3} attitude {:?}",
                roll.to_degrees(),
                rep.displacement_m.as_slice(),
                rep.gear_force_n[0].z,
                rep.gear_force_n[1].z,
                rep.gear_force_n[2].z,
                rep.slipping,
                1.0 - rep.slide_margin,
                rep.attitude_rpy_rad.map(|x| x.to_degrees()).as_slice()
            );
            let _ = e;
        }
    }
    let el = t0.elapsed();
    println!("partial {first_partial:?} onset {onset:?} lift {lift:?} tip {tip:?}");
    println!(
        "{} comm steps of {h} s in {:?}: {:.2} us per comm step",
        steps,
        el,
        el.as_secs_f64() * 1e6 / steps as f64
    );
}
