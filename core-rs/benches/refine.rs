//! Native refinement benchmark, the "native" column of `npm run bench`.
//!
//! `cargo bench -p asub --bench refine -- CASE...` where a case is
//! `points,arity,dim,n,levels,closed|open[,level-by-level]`; prints one JSON object per case with the median
//! seconds over several runs after a warm-up, and output points per second.

use asub::{Refiner, Scheme, Topology, Workspace};
use std::time::Instant;

fn polygon(n: usize, dim: usize) -> Vec<f64> {
    (0..n)
        .flat_map(|i| {
            let t = std::f64::consts::TAU * i as f64 / n as f64;
            (0..dim).map(move |d| ((d + 1) as f64 * t).cos() * (1.0 + 0.1 * (7.0 * t).sin()))
        })
        .collect()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn run_case(spec: &str) -> Result<String, String> {
    let f: Vec<&str> = spec.split(',').collect();
    if !(6..=7).contains(&f.len()) || f.get(6).is_some_and(|x| *x != "level-by-level") {
        return Err(format!("case {spec:?}: expected points,arity,dim,n,levels,closed|open[,level-by-level]"));
    }
    let num = |i: usize| f[i].parse::<usize>().map_err(|e| format!("case {spec:?}: {e}"));
    let (points, arity, dim, n, levels) = (num(0)?, num(1)?, num(2)?, num(3)?, num(4)?);
    let topology = if f[5] == "open" { Topology::Open } else { Topology::Closed };
    let scheme = Scheme::new(points as u32, arity as u32).map_err(|e| e.to_string())?;
    let refiner = Refiner::new(&scheme).with_budget(u64::MAX).with_composite_levels(f.len() == 6);
    let coords = polygon(n, dim);
    let mut workspace = Workspace::new();
    let mut count = 0;
    let mut checksum = 0.0;
    let mut times = Vec::new();
    let runs = 7;
    for run in 0..runs + 2 {
        let start = Instant::now();
        let out =
            refiner.refine_with(&mut workspace, &coords, dim, levels as u32, topology).map_err(|e| e.to_string())?;
        let seconds = start.elapsed().as_secs_f64();
        count = out.len() / dim;
        checksum = out.iter().step_by(997).sum::<f64>();
        if run >= 2 {
            times.push(seconds);
        }
    }
    let seconds = median(times);
    Ok(format!(
        "{{\"case\":\"{spec}\",\"points_out\":{count},\"seconds\":{seconds},\"points_per_second\":{},\"checksum\":{}}}",
        count as f64 / seconds,
        checksum
    ))
}

fn main() {
    let cases: Vec<String> = std::env::args().skip(1).filter(|a| !a.starts_with("--")).collect();
    let cases = if cases.is_empty() {
        vec![
            "3,3,2,1000,8,closed".into(),
            "5,3,3,1000,6,closed".into(),
            "3,5,2,1000,5,open".into(),
            "4,2,2,1000,8,closed".into(),
        ]
    } else {
        cases
    };
    for case in cases {
        match run_case(&case) {
            Ok(line) => println!("{line}"),
            Err(e) => {
                eprintln!("bench: {e}");
                std::process::exit(2);
            }
        }
    }
}
