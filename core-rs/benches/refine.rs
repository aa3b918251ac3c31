//! Native refinement benchmark, the "native" column of `npm run bench`.
//!
//! `cargo bench -p asub --bench refine -- [--runs R] [--warmups W] CASE...` where a case is
//! `points,arity,dim,n,levels,closed|open[,level-by-level]`; prints one JSON object per case
//! with the median seconds of `R` runs (default 7) after `W` warm-ups (default 2), and output
//! points per second. With `--serve` it reads cases on stdin and answers each with one timed
//! run: `npm run bench` uses that to take turns with the JavaScript contenders.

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

/// One case, ready to refine again and again in the same buffers.
struct Case {
    spec: String,
    refiner: Refiner,
    coords: Vec<f64>,
    dim: usize,
    levels: u32,
    topology: Topology,
    workspace: Workspace,
}

impl Case {
    fn parse(spec: &str) -> Result<Case, String> {
        let f: Vec<&str> = spec.split(',').collect();
        if !(6..=7).contains(&f.len()) || f.get(6).is_some_and(|x| *x != "level-by-level") {
            return Err(format!("case {spec:?}: expected points,arity,dim,n,levels,closed|open[,level-by-level]"));
        }
        let num = |i: usize| f[i].parse::<usize>().map_err(|e| format!("case {spec:?}: {e}"));
        let (points, arity, dim, n, levels) = (num(0)?, num(1)?, num(2)?, num(3)?, num(4)?);
        let topology = if f[5] == "open" { Topology::Open } else { Topology::Closed };
        let scheme = Scheme::new(points as u32, arity as u32).map_err(|e| e.to_string())?;
        let refiner = Refiner::new(&scheme).with_budget(u64::MAX).with_composite_levels(f.len() == 6);
        Ok(Case {
            spec: spec.to_string(),
            refiner,
            coords: polygon(n, dim),
            dim,
            levels: levels as u32,
            topology,
            workspace: Workspace::new(),
        })
    }

    /// Seconds of one refinement, output point count and a checksum (so that none is optimised away).
    fn run(&mut self) -> Result<(f64, usize, f64), String> {
        let start = Instant::now();
        let out = self
            .refiner
            .refine_with(&mut self.workspace, &self.coords, self.dim, self.levels, self.topology)
            .map_err(|e| e.to_string())?;
        let seconds = start.elapsed().as_secs_f64();
        Ok((seconds, out.len() / self.dim, out.iter().step_by(997).sum::<f64>()))
    }

    /// The median of `runs` runs after `warmups`, as one JSON line.
    fn report(&mut self, runs: usize, warmups: usize) -> Result<String, String> {
        let mut times = Vec::new();
        let (mut count, mut checksum) = (0, 0.0);
        for run in 0..runs + warmups {
            let (seconds, c, sum) = self.run()?;
            (count, checksum) = (c, sum);
            if run >= warmups {
                times.push(seconds);
            }
        }
        let seconds = median(times);
        Ok(format!(
            "{{\"case\":\"{}\",\"points_out\":{count},\"seconds\":{seconds},\"points_per_second\":{},\"checksum\":{}}}",
            self.spec,
            count as f64 / seconds,
            checksum
        ))
    }
}

/// `--serve`: one case per line on stdin, one timed run per line on stdout (after two warm-ups
/// the first time a case is seen), each case keeping its buffers: `npm run bench` takes turns
/// with it without starting a process per run.
fn serve() -> Result<(), String> {
    use std::io::{BufRead, Write};
    let mut cases: std::collections::HashMap<String, Case> = std::collections::HashMap::new();
    let mut stdout = std::io::stdout().lock();
    for line in std::io::stdin().lock().lines() {
        let spec = line.map_err(|e| e.to_string())?.trim().to_string();
        let report = match cases.entry(spec.clone()) {
            std::collections::hash_map::Entry::Occupied(mut e) => e.get_mut().report(1, 0),
            std::collections::hash_map::Entry::Vacant(e) => e.insert(Case::parse(&spec)?).report(1, 2),
        }?;
        writeln!(stdout, "{report}").and_then(|_| stdout.flush()).map_err(|e| e.to_string())?;
    }
    Ok(())
}

fn main() {
    let mut args = std::env::args().skip(1);
    let (mut runs, mut warmups, mut cases) = (7usize, 2usize, Vec::new());
    while let Some(arg) = args.next() {
        let mut count = |flag: &str| match args.next().map(|v| v.parse::<usize>()) {
            Some(Ok(n)) if n >= 1 || flag == "--warmups" => n,
            _ => {
                eprintln!("bench: {flag} expects a count");
                std::process::exit(2);
            }
        };
        match arg.as_str() {
            "--serve" => {
                if let Err(e) = serve() {
                    eprintln!("bench: {e}");
                    std::process::exit(2);
                }
                return;
            }
            "--runs" => runs = count("--runs"),
            "--warmups" => warmups = count("--warmups"),
            // cargo passes --bench to harness = false benches.
            a if a.starts_with("--") => {}
            _ => cases.push(arg),
        }
    }
    if cases.is_empty() {
        cases = ["3,3,2,1000,8,closed", "5,3,3,1000,6,closed", "3,5,2,1000,5,open", "4,2,2,1000,8,closed"]
            .map(String::from)
            .to_vec();
    }
    for case in cases {
        match Case::parse(&case).and_then(|mut c| c.report(runs, warmups)) {
            Ok(line) => println!("{line}"),
            Err(e) => {
                eprintln!("bench: {e}");
                std::process::exit(2);
            }
        }
    }
}
