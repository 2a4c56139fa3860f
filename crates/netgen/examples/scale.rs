//! Wall time per stage and peak memory on a generated network, release mode:
//!
//! ```text
//! cargo run --release -p pipedyn-netgen --example scale -- --nodes 100000 [--seed 1]
//!     [--valves-as-masses] [--consistent] [--modes 50] [--block B] [--basis N] [--slice S]
//! ```
//!
//! Stages: generate, parse + validate, mesh + static assembly, symbolic analysis, numeric
//! Cholesky, one static solve (gravity), the whole static analysis (`statics::solve`, which
//! repeats mesh, assembly and factorisation), dynamic assembly (K with snubbers, M), and
//! the lowest modes with the Sturm check (`pipedyn_linalg::eigen::solve`). Peak resident
//! memory is VmHWM of /proc/self/status (Linux), printed after every stage: criterion
//! cannot report memory, and a process that runs every stage once is the honest measure.

use pipedyn_analysis::modal::DynamicSystem;
use pipedyn_fem::{MassModel, Mesh, Regime, System};
use pipedyn_linalg::eigen::{self, EigenRequest};
use pipedyn_linalg::{Cholesky, Ldlt, SymbolicCholesky};
use std::time::Instant;

fn status_kib(key: &str) -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with(key))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

fn mib(key: &str) -> String {
    status_kib(key).map_or("n/a".into(), |k| format!("{:.0}", k as f64 / 1024.0))
}

/// CPU time of the process so far (user + system, all threads), from /proc/self/stat
/// (fields 14 and 15, in clock ticks of 1/100 s on Linux); 0 where not available.
fn cpu_seconds() -> f64 {
    let Ok(s) = std::fs::read_to_string("/proc/self/stat") else {
        return 0.0;
    };
    // the command name (field 2) is in parentheses and may hold spaces
    let rest = s.rsplit_once(')').map_or("", |r| r.1);
    let f: Vec<f64> = rest
        .split_whitespace()
        .skip(11)
        .take(2)
        .filter_map(|v| v.parse().ok())
        .collect();
    f.iter().sum::<f64>() / 100.0
}

struct Clock(Instant, f64);

impl Clock {
    fn lap(&mut self, stage: &str, extra: &str) -> f64 {
        let s = self.0.elapsed().as_secs_f64();
        let cpu = cpu_seconds();
        println!(
            "{stage:<28} {s:>9.3} s   cpu {:>6.2} s   peak RSS {:>6} MiB   RSS {:>6} MiB   {extra}",
            cpu - self.1,
            mib("VmHWM:"),
            mib("VmRSS:")
        );
        self.0 = Instant::now();
        self.1 = cpu;
        s
    }
}

fn arg<T: std::str::FromStr>(args: &[String], name: &str) -> Option<T> {
    let i = args.iter().position(|a| a == name)?;
    args.get(i + 1)?.parse().ok()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let nodes: usize = arg(&args, "--nodes").ok_or("usage: scale --nodes N [--seed S]")?;
    let mut p = pipedyn_netgen::Params::new(nodes, arg(&args, "--seed").unwrap_or(1));
    p.rigid_valves = !args.iter().any(|a| a == "--valves-as-masses");
    p.modes = arg(&args, "--modes").unwrap_or(50);
    let consistent = args.iter().any(|a| a == "--consistent");
    println!(
        "network: target {nodes} nodes, seed {}, valves {}, {} mass, {} threads (rayon)",
        p.seed,
        if p.rigid_valves { "rigid" } else { "as masses" },
        if consistent { "consistent" } else { "lumped" },
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    let mut c = Clock(Instant::now(), cpu_seconds());
    let net = pipedyn_netgen::generate(&p)?;
    c.lap("generate", &format!("{} bytes of TOML", net.toml.len()));
    let model = pipedyn_model::parse(&net.toml, "generated.toml").map_err(|e| e.render())?;
    drop(net);
    let s = &model.structure;
    c.lap(
        "parse + validate",
        &format!("{} model nodes", s.nodes.len()),
    );
    let mesh = Mesh::build(s)?;
    let n_mesh = mesh.n_nodes();
    let system = System::new(s, mesh, &[]);
    let k = system.stiffness(Regime::Static)?;
    c.lap(
        "mesh + assemble K (static)",
        &format!(
            "{n_mesh} mesh nodes, {} equations, {} nnz(L of K)",
            system.n_free(),
            k.ff.nnz_lower()
        ),
    );
    let symbolic = SymbolicCholesky::analyse(&k.ff)?;
    c.lap(
        "symbolic analysis",
        &format!("{} nnz in the factor", symbolic.factor_len()),
    );
    let chol = Cholesky::factor_with(&symbolic, &k.ff)?;
    let t_num = c.lap("numeric Cholesky", "");
    let lc = s.load_case("W").ok_or("no load case W")?;
    let f = system.load_vector(s, lc);
    let mut u = f.free.clone();
    chol.solve_in_place(&mut u);
    let t_solve = c.lap("load vector + solve (W)", "");
    println!(
        "{:<28} {:>9.3} s   (numeric factorisation + solve: the target ≤ 1 s at 100k)",
        "  static after assembly",
        t_num + t_solve
    );
    drop((chol, symbolic, k, system, u, f));
    let r = pipedyn_analysis::statics::solve(s, &["W", "T1"])?;
    c.lap(
        "statics::solve (W, T1)",
        &format!(
            "residual {:.1e}, {:.1e}",
            r[0].check.residual, r[1].check.residual
        ),
    );
    drop(r);
    let mass = if consistent {
        MassModel::Consistent
    } else {
        MassModel::Lumped
    };
    let d = DynamicSystem::new(s, mass)?;
    c.lap("dynamic assembly (K, M)", "");
    let req = EigenRequest {
        n_modes: Some(p.modes),
        block_size: arg(&args, "--block"),
        max_basis: arg(&args, "--basis"),
        slice_modes: arg(&args, "--slice"),
        ..Default::default()
    };
    match eigen::solve(&d.k.ff, &d.m.ff, &req) {
        Ok(sol) => {
            let st = &sol.stats;
            c.lap(
                &format!("{} modes + Sturm check", p.modes),
                &format!(
                    "f1 {:.4} Hz, f{} {:.4} Hz; Sturm {} below σ, {} found: {}; {} factorisations, {} solves, {} restarts; factor {:.2} s, Lanczos {:.2} s",
                    sol.values[0].sqrt() / std::f64::consts::TAU,
                    sol.values.len(),
                    sol.values.last().copied().unwrap_or(0.0).sqrt() / std::f64::consts::TAU,
                    sol.check.expected_below,
                    sol.check.found_below,
                    if sol.check.passed { "passed" } else { "FAILED" },
                    st.factorizations,
                    st.solves,
                    st.restarts,
                    st.seconds_factor,
                    st.seconds_lanczos
                ),
            );
        }
        Err(e) => {
            c.lap(
                &format!("{} modes + Sturm check", p.modes),
                &format!("FAILED: {e}"),
            );
        }
    }
    // Where the eigen time goes: the driver's factorisations and solves, timed alone on
    // K (σ = 0 has the pattern and cost of K − σM): the rest of the solve is Lanczos
    // orthogonalisation, Rayleigh–Ritz and restarts.
    let (ku, mu) = pipedyn_linalg::SymSparse::on_union_pattern(&d.k.ff, &d.m.ff)?;
    let k_m = ku.lin_comb(1.0, &mu, 0.0)?;
    let sym = SymbolicCholesky::analyse(&k_m)?;
    c.lap("  (symbolic of K − σM)", "");
    let ld = Ldlt::factor_with(&sym, &k_m)?;
    let t_f = c.lap("  (one LDLᵀ of K − σM)", "");
    let nb = 4;
    let mut x = vec![1.0; k_m.n() * nb];
    ld.solve_many_in_place(&mut x, nb);
    c.lap("  (first solve: solver set-up)", "");
    for _ in 0..25 {
        ld.solve_many_in_place(&mut x, nb);
    }
    let t_s = c.lap("  (100 solves, blocks of 4)", "");
    println!(
        "  per factorisation {t_f:.3} s, per solve {:.4} s",
        t_s / 100.0
    );
    println!("peak RSS of the run: {} MiB", mib("VmHWM:"));
    Ok(())
}
