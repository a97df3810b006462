//! Every MotionBenchMaker request in benches/mbm parses: a start joint state and a goal
//! of joint constraints over the planning group it names.

use crate::common;

use pathmodes::io::load_moveit_request;

#[test]
fn every_motionbenchmaker_request_parses() {
    let mbm = common::data("mbm");
    let mut count = 0;
    for robot in ["panda", "ur5"] {
        for scenario in std::fs::read_dir(mbm.join(robot)).unwrap() {
            let scenario = scenario.unwrap().path();
            for file in std::fs::read_dir(&scenario).unwrap() {
                let file = file.unwrap().path();
                let name = file.file_name().unwrap().to_string_lossy().to_string();
                if !name.starts_with("request") {
                    continue;
                }
                let r = load_moveit_request(&file).unwrap_or_else(|e| panic!("{e}"));
                let group = if robot == "panda" {
                    "panda_arm"
                } else {
                    "manipulator"
                };
                assert_eq!(r.group_name.as_deref(), Some(group), "{}", file.display());
                let arm_joints = if robot == "panda" { 7 } else { 6 };
                assert_eq!(r.goal.len(), arm_joints, "{}", file.display());
                for (joint, _) in &r.goal {
                    assert!(
                        r.start_position(joint).is_some(),
                        "{}: {joint}",
                        file.display()
                    );
                }
                count += 1;
            }
        }
    }
    assert_eq!(count, 1400, "7 scenarios × 100 problems × 2 robots");
}
