use pathmodes::io::{AnyProblem, load_problem};
use pathmodes::optimize::Simplifier;
use pathmodes::prelude::*;
fn main() {
    let loaded = load_problem("worlds/sphere.toml".as_ref()).unwrap();
    let AnyProblem::Sphere(p) = loaded.problem else { panic!() };
    for dir in [1.0f64, -1.0] {
        let (a0, a1) = (-0.62f64, if dir > 0.0 { 2.68 } else { 2.68 - std::f64::consts::TAU });
        let mut path = vec![p.start];
        for k in 0..=20 {
            let psi = a0 + (a1 - a0) * k as f64 / 20.0;
            let al = 0.75f64;
            let v = [-al.cos(), al.sin() * psi.cos(), al.sin() * psi.sin()];
            path.push(p.space.project(v));
        }
        path.push(p.goal);
        println!("valid {}", p.check_path(&path));
        let opt = Simplifier::default();
        for i in 0..300 {
            let before = p.path_cost(&path);
            path = opt.iterate(&p, &path, i);
            if i % 30 == 0 { println!("{i}: {before:.4} -> {:.4}", p.path_cost(&path)); }
        }
        let pts: Vec<[f64;3]> = path.iter().map(|s| p.space.embed(s)).collect();
        let dm = pts.iter().map(|q| ((q[0]+1.0).powi(2)+q[1]*q[1]+q[2]*q[2]).sqrt()).fold(9.0, f64::min);
        let dp = pts.iter().map(|q| ((q[0]-1.0).powi(2)+q[1]*q[1]+q[2]*q[2]).sqrt()).fold(9.0, f64::min);
        println!("dir {dir}: cost {:.4} min dist -x {dm:.3} +x {dp:.3}", p.path_cost(&path));
    }
}
