use helideck::model::*;
#[test]
fn probe() {
    for (name, toml) in helideck::model::SHIPPED {
        let ac = Aircraft::from_toml_str(toml).unwrap();
        let base = Config::reference(ac.friction_efficiency);
        for (l, la) in [(true,false),(false,false),(true,true),(false,true)] {
            let p = Plant::new(&ac, &Config{tail_wheel_locked:l, lashed:la, ..base}, &DeckState::default());
            println!("{name} locked {l} lashed {la}: limit {}", p.step_limit_s());
        }
        println!("{name} default {}", default_step_s(&ac));
    }
}
