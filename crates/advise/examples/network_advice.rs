//! One advice run on the benchmark network (`benches/common`: 1,000 nodes, ~200 candidate
//! rests, 3 excitations, every code category) with the time split of its evaluations:
//!
//! ```sh
//! cargo run --release -p pipedyn-advise --example network_advice          # composed models
//! cargo run --release -p pipedyn-advise --example network_advice -- parse # every set parsed
//! cargo run --release -p pipedyn-advise --example network_advice -- full  # no bounds: every set in full
//! cargo run --release -p pipedyn-advise --example network_advice -- write FILE # the model
//! ```

#[path = "../benches/common/mod.rs"]
mod common;

use std::time::Instant;

fn main() {
    let (text, n) = common::network_model();
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("write") {
        std::fs::write(&args[1], &text).expect("write the model");
        return;
    }
    let t = Instant::now();
    let reps = 20;
    for _ in 0..reps {
        pipedyn_model::parse(&text, "network.toml").expect("valid");
    }
    let parse = t.elapsed().as_secs_f64() / reps as f64;
    let arg = |a: &str| args.iter().any(|x| x == a);
    let options = pipedyn_advise::Options {
        compose: !arg("parse"),
        bounds: !arg("full"),
    };
    let a = pipedyn_advise::advise_with(&text, "network.toml", options).expect("advice");
    println!("{}", pipedyn_advise::report::text(&a));
    println!(
        "candidates {n}, threads {}, compose {}, bounds {}: {} sets ({} in full, {} bound runs), {:.2} s of evaluations ({:.1} sets per second), {:.2} s in all; one parse {:.1} ms",
        rayon::current_num_threads(),
        options.compose,
        options.bounds,
        a.sets,
        a.evaluations,
        a.bound_evaluations,
        a.eval_seconds,
        a.sets as f64 / a.eval_seconds,
        a.seconds,
        parse * 1e3
    );
    let total: f64 = a
        .split
        .iter()
        .filter(|(k, _)| !k.starts_with(' '))
        .map(|(_, v)| v)
        .sum();
    println!("split (thread seconds, all evaluations):");
    for (k, v) in &a.split {
        println!("  {k:<70} {v:9.2} s  {:5.1} %", 100.0 * v / total);
    }
}
