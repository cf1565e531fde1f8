//! The paper model's 5 s run at 1 kHz once, for profiles (`valgrind --tool=callgrind`).
fn main() {
    let mech = pickarm_core::mbd::load_mechanism("eggplant").expect("built-in");
    let options = pickarm_core::mbd::SimulationOptions {
        end: Some(5.0),
        steps: Some(5000),
        ..Default::default()
    };
    let res = pickarm_core::mbd::simulate(&mech, &options).expect("runs");
    println!("{}", res.times.len());
}
