//! The advisor's benchmark model (issue 14, item 5): `pipedyn generate --nodes 1000 --seed 1`
//! (`pipedyn_netgen`, default parameters) with
//!
//! - every code category of B31.3-2020: sustained `SUS = W`, operating `OPE = W + T1`,
//!   expansion `EXP = OPE − SUS` (T1 7,000 cycles), occasional `OCC = SUS + WIND` (ABS),
//!   hydrotest `HYDRO = HYD` (weight and the design pressure; the check raises it to the
//!   test pressure), and the pressure design of every element; `pad_thickness = "8 mm"` on
//!   the reinforced tees (the generator writes none);
//! - three running-speed excitations: 1480 rpm 1× and 2×, 2980 rpm, 600 rpm;
//! - `[advise]` with rests as candidates at [`CANDIDATES`] nodes spread evenly over the node
//!   labels that carry neither an anchor nor a rest.
//!
//! Shared by the criterion bench (`benches/advise.rs`) and the one-shot measurement with
//! its time split (`examples/network_advice.rs`).

use pipedyn_netgen::route::Sup;

/// Candidate locations.
pub const CANDIDATES: usize = 200;

/// The model file text and its number of candidate locations.
#[allow(dead_code)] // not used by every target that includes this module
pub fn network_model() -> (String, usize) {
    network_model_of(1000, CANDIDATES)
}

/// The same model made of a network of `nodes` nodes (seed 1) with up to `candidates`
/// candidate rests.
pub fn network_model_of(nodes: usize, candidates: usize) -> (String, usize) {
    let net = pipedyn_netgen::generate(&pipedyn_netgen::Params::new(nodes, 1)).expect("generate");
    let mut text = String::with_capacity(net.toml.len() + 8192);
    for line in net.toml.lines() {
        text.push_str(line);
        text.push('\n');
        if line == "type = \"reinforced\"" {
            text.push_str("pad_thickness = \"8 mm\"\n");
        }
    }
    let supported = |n: u32| {
        net.numbered
            .supports
            .iter()
            .any(|(s, k)| *s == n && matches!(k, Sup::Anchor | Sup::Rest | Sup::Spring(_)))
    };
    let free: Vec<u32> = net
        .numbered
        .positions
        .iter()
        .map(|p| p.0)
        .filter(|&n| !supported(n))
        .collect();
    let nodes: Vec<u32> = (0..candidates.min(free.len()))
        .map(|i| free[i * free.len() / candidates.min(free.len())])
        .collect();
    // the occasional load: a lateral wind force at two nodes of the first header run
    let (w1, w2) = (net.numbered.positions[4].0, net.numbered.positions[8].0);
    text.push_str(&format!(
        r#"
[[load_case]]
name = "WIND"
[[load_case.force]]
node = {w1}
fz = 2000
[[load_case.force]]
node = {w2}
fz = 2000

[[load_case]]
name = "HYD"
gravity = true
pressure = "P1"

[code]
code = "B31.3"
edition = "2020"
cycles = {{ T1 = 7000 }}

[[code.combination]]
name = "SUS"
category = "sustained"
cases = ["W"]

[[code.combination]]
name = "OPE"
category = "operating"
cases = ["W", "T1"]

[[code.combination]]
name = "EXP"
category = "expansion"
cases = ["OPE", "SUS"]
factors = [1, -1]

[[code.combination]]
name = "OCC"
category = "occasional"
method = "abs"
cases = ["SUS", "WIND"]

[[code.combination]]
name = "HYDRO"
category = "hydrotest"
cases = ["HYD"]

[[excitation]]
name = "Pump 1480 rpm"
type = "running_speed"
speed = "1480 rpm"
orders = [1, 2]

[[excitation]]
name = "Compressor 2980 rpm"
type = "running_speed"
speed = "2980 rpm"

[[excitation]]
name = "Fan 600 rpm"
type = "running_speed"
speed = "600 rpm"

[advise]
alternatives = 2

[[advise.candidates]]
nodes = {nodes:?}
kinds = ["rest"]
"#
    ));
    (text, nodes.len())
}
