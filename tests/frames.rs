//! Frames and conventions: the axis presets against matrices written out by hand, the ENU/NED and
//! Unity/ROS maps against MAVROS's and ROS-TCP-Connector's own formulas, the engines' Euler
//! conventions against numbers from their sources (tests/fixtures/conventions/make.py says which),
//! passive values, frame options on trajectories, and `rot identify`.

mod common;

use common::cli::{numbers, ok, piped, run, stderr, stdout, tempdir};
use common::Rng;
use std::path::PathBuf;

type M3 = [[f64; 3]; 3];

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/conventions")
        .join(name)
}

/// The rows of a fixture, without its header.
fn rows(name: &str) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(fixture(name)).unwrap();
    text.lines()
        .skip(1)
        .map(|l| l.split(',').map(|t| t.parse().unwrap()).collect())
        .collect()
}

/// The lines of numbers `rot ARGS --file FIXTURE -o text` prints.
fn through(name: &str, args: &[&str]) -> Vec<Vec<f64>> {
    let path = fixture(name);
    let mut all = args.to_vec();
    all.extend(["--file", path.to_str().unwrap(), "-o", "text"]);
    ok(&all).lines().map(numbers).collect()
}

/// The largest difference between two quaternions, up to their sign.
fn quat_gap(a: &[f64], b: &[f64]) -> f64 {
    let gap = |s: f64| (0..4).map(|i| (a[i] - s * b[i]).abs()).fold(0.0, f64::max);
    gap(1.0).min(gap(-1.0))
}

fn max_gap(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn product(a: M3, b: M3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

fn transpose(m: M3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| m[j][i]))
}

fn flat(m: M3) -> Vec<f64> {
    m.iter().flatten().copied().collect()
}

fn matrix(v: &[f64]) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| v[3 * i + j]))
}

fn rx(a: f64) -> M3 {
    let (s, c) = a.sin_cos();
    [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
}

fn ry(a: f64) -> M3 {
    let (s, c) = a.sin_cos();
    [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
}

fn rz(a: f64) -> M3 {
    let (s, c) = a.sin_cos();
    [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
}

const EPS: f64 = f64::EPSILON;

/// How far the engines' formulas, computed in doubles from deg·π/180 (rounded, for angles up to
/// 400°), may be from the exact values: the sines of a rounded argument of 7 rad are off by 1e-15.
const ENGINE: f64 = 4e-15;

/// The maps of the presets, each written out from the letters: row i is where the new axis i points
/// among the old axes.
const MAPS: &[(&str, M3)] = &[
    ("ros:opencv", [[0., -1., 0.], [0., 0., -1.], [1., 0., 0.]]),
    ("opencv:ros", [[0., 0., 1.], [-1., 0., 0.], [0., -1., 0.]]),
    (
        "opencv:opengl",
        [[1., 0., 0.], [0., -1., 0.], [0., 0., -1.]],
    ),
    ("ros:opengl", [[0., -1., 0.], [0., 0., 1.], [-1., 0., 0.]]),
    (
        "ros-optical:opencv",
        [[1., 0., 0.], [0., 1., 0.], [0., 0., 1.]],
    ),
    ("flu:frd", [[1., 0., 0.], [0., -1., 0.], [0., 0., -1.]]),
    ("enu:ned", [[0., 1., 0.], [1., 0., 0.], [0., 0., -1.]]),
    ("ned:enu", [[0., 1., 0.], [1., 0., 0.], [0., 0., -1.]]),
    ("unity:ros", [[0., 0., 1.], [-1., 0., 0.], [0., 1., 0.]]),
    ("ros:unity", [[0., -1., 0.], [0., 0., 1.], [1., 0., 0.]]),
    ("unreal:ros", [[1., 0., 0.], [0., -1., 0.], [0., 0., 1.]]),
    ("unity:unreal", [[0., 0., 1.], [1., 0., 0.], [0., 1., 0.]]),
    ("nwu:enu", [[0., -1., 0.], [1., 0., 0.], [0., 0., 1.]]),
];

fn det(m: M3) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

#[test]
fn presets_map_axes_as_written_out_by_hand() {
    for (change, s) in MAPS {
        let option = if det(*s) > 0.0 { "--world" } else { "--axes" };
        for (j, e) in ["1 0 0", "0 1 0", "0 0 1"].iter().enumerate() {
            let mut args = vec!["apply", option, change, "rz:0"];
            args.extend(e.split(' '));
            let column = numbers(&ok(&args));
            assert_eq!(column, [s[0][j], s[1][j], s[2][j]], "{change}, e{}", j + 1);
        }
    }
}

/// Each preset's axes, written out from its letters: row i is the direction of its axis i in the
/// reference of its kind (FLU for bodies, ENU for worlds).
const PRESETS: &[(&str, bool, M3)] = &[
    ("ros", false, [[1., 0., 0.], [0., 1., 0.], [0., 0., 1.]]),
    ("flu", false, [[1., 0., 0.], [0., 1., 0.], [0., 0., 1.]]),
    ("frd", false, [[1., 0., 0.], [0., -1., 0.], [0., 0., -1.]]),
    (
        "opencv",
        false,
        [[0., -1., 0.], [0., 0., -1.], [1., 0., 0.]],
    ),
    (
        "ros-optical",
        false,
        [[0., -1., 0.], [0., 0., -1.], [1., 0., 0.]],
    ),
    (
        "opengl",
        false,
        [[0., -1., 0.], [0., 0., 1.], [-1., 0., 0.]],
    ),
    ("unity", false, [[0., -1., 0.], [0., 0., 1.], [1., 0., 0.]]),
    ("unreal", false, [[1., 0., 0.], [0., -1., 0.], [0., 0., 1.]]),
    ("enu", true, [[1., 0., 0.], [0., 1., 0.], [0., 0., 1.]]),
    ("ned", true, [[0., 1., 0.], [1., 0., 0.], [0., 0., -1.]]),
];

/// Every pair of presets of one kind maps coordinates by S = D_B D_Aᵀ; pairs of two kinds are
/// refused.
#[test]
fn every_pair_of_presets_maps_by_its_definition() {
    let basis = "1 0 0\n0 1 0\n0 0 1\n";
    for (a, world_a, da) in PRESETS {
        for (b, world_b, db) in PRESETS {
            let change = format!("{a}:{b}");
            let args = ["apply", "--axes", &change, "rz:0"];
            if world_a != world_b {
                let e = stderr(&piped(&args, basis).code(2));
                assert!(e.contains("share no directions"), "{change}: {e}");
                continue;
            }
            let s = product(*db, transpose(*da));
            let out = stdout(&piped(&args, basis).success());
            let columns: Vec<Vec<f64>> = out.lines().map(numbers).collect();
            for j in 0..3 {
                assert_eq!(
                    columns[j],
                    [s[0][j], s[1][j], s[2][j]],
                    "{change}, e{}",
                    j + 1
                );
            }
        }
    }
}

#[test]
fn rotations_and_poses_become_s_r_s_transposed() {
    let mut rng = Rng::new(13);
    for (change, s) in MAPS {
        let q = rng.quaternion();
        let q_text = q.map(|c| c.to_string()).join(",");
        let r = matrix(&numbers(&ok(&[
            "convert", "--from", "quat", "--to", "matrix", &q_text,
        ])));
        let expected = product(product(*s, r), transpose(*s));
        let got = numbers(&ok(&[
            "convert", "--from", "quat", "--to", "matrix", "--axes", change, &q_text,
        ]));
        assert!(
            max_gap(&got, &flat(expected)) <= 4.0 * EPS,
            "{change}: {got:?}"
        );
        // A pose: the translation is S t, exactly.
        let tq = format!("1.5,-2.25,3,{q_text}");
        let got = numbers(&ok(&[
            "convert", "--from", "tq", "--to", "tq", "--axes", change, &tq,
        ]));
        let t = [1.5, -2.25, 3.0];
        let st: Vec<f64> = (0..3)
            .map(|i| (0..3).map(|k| s[i][k] * t[k]).sum())
            .collect();
        assert_eq!(got[..3], st[..], "{change}");
    }
    // Different maps of the two frames: S_w R S_bᵀ.
    let (w, b) = (MAPS[6].1, MAPS[5].1);
    let r = matrix(&numbers(&ok(&[
        "convert", "--from", "ypr", "-d", "--to", "matrix", "30", "20", "10",
    ])));
    let got = numbers(&ok(&[
        "convert", "--from", "ypr", "-d", "--to", "matrix", "--world", "enu:ned", "--body",
        "flu:frd", "30", "20", "10",
    ]));
    assert!(max_gap(&got, &flat(product(product(w, r), transpose(b)))) <= 4.0 * EPS);
}

#[test]
fn enu_ned_agrees_with_mavros() {
    let expected = rows("mavros_ned_enu.csv");
    let got = through(
        "mavros_ned_enu.csv",
        &[
            "convert", "--world", "enu:ned", "--body", "flu:frd", "--to", "xyzw",
        ],
    );
    assert_eq!(got.len(), expected.len());
    for (g, e) in got.iter().zip(&expected) {
        assert!(quat_gap(g, &e[4..]) <= 2.0 * EPS, "{e:?}: {g:?}");
    }
    // Vectors: S_w v, exactly (MAVROS's transform_frame_enu_ned).
    let expected = rows("mavros_vectors.csv");
    let got = through(
        "mavros_vectors.csv",
        &["apply", "--world", "enu:ned", "rz:0", "--columns", "x,y,z"],
    );
    for (g, e) in got.iter().zip(&expected) {
        assert_eq!(g[..], e[3..], "{e:?}");
    }
}

#[test]
fn unity_to_ros_agrees_with_ros_tcp_connector() {
    let expected = rows("ros_tcp_flu_ruf.csv");
    let got = through(
        "ros_tcp_flu_ruf.csv",
        &[
            "convert",
            "--axes",
            "unity:ros",
            "--columns",
            "ux,uy,uz,uw",
            "--from",
            "xyzw",
            "--to",
            "xyzw",
        ],
    );
    assert_eq!(got.len(), expected.len());
    for (g, e) in got.iter().zip(&expected) {
        assert!(quat_gap(g, &e[4..]) <= EPS, "{e:?}: {g:?}");
    }
    // And back: ros:unity undoes it.
    let back = through(
        "ros_tcp_flu_ruf.csv",
        &[
            "convert",
            "--axes",
            "ros:unity",
            "--columns",
            "fx,fy,fz,fw",
            "--from",
            "xyzw",
            "--to",
            "xyzw",
        ],
    );
    for (g, e) in back.iter().zip(&expected) {
        assert!(quat_gap(g, &e[..4]) <= EPS, "{e:?}: {g:?}");
    }
    let expected = rows("ros_tcp_vectors.csv");
    let got = through(
        "ros_tcp_vectors.csv",
        &[
            "apply",
            "--axes",
            "unity:ros",
            "rz:0",
            "--columns",
            "ux,uy,uz",
        ],
    );
    for (g, e) in got.iter().zip(&expected) {
        assert_eq!(g[..], e[3..], "{e:?}");
    }
}

/// README recipe: Unity's inspector angles (x, y, z in degrees, applied z, x, y about the fixed
/// axes) are `--seq zxy --angle-order xyz -d`; with `--axes unity:ros` they are a ROS rotation.
#[test]
fn unity_inspector_angles_agree_with_unity_mathematics() {
    let expected = rows("unity_euler.csv");
    let reading = [
        "convert",
        "--columns",
        "x,y,z",
        "--from",
        "euler",
        "--seq",
        "zxy",
        "--angle-order",
        "xyz",
        "-d",
    ];
    let got = through(
        "unity_euler.csv",
        &[&reading[..], &["--to", "xyzw"]].concat(),
    );
    assert_eq!(got.len(), expected.len());
    for (g, e) in got.iter().zip(&expected) {
        assert!(quat_gap(g, &e[3..]) <= ENGINE, "{e:?}: {g:?}");
    }
    // In ROS axes: ROS-TCP-Connector's To<FLU>() of Unity's quaternion, (z, −x, y, −w).
    let ros = through(
        "unity_euler.csv",
        &[&reading[..], &["--to", "xyzw", "--axes", "unity:ros"]].concat(),
    );
    for (g, e) in ros.iter().zip(&expected) {
        let flu = [e[5], -e[3], e[4], -e[6]];
        assert!(quat_gap(g, &flu) <= ENGINE, "{e:?}: {g:?}");
    }
    // And the values come back in the inspector's order.
    let mut args = reading[3..].to_vec();
    args.insert(0, "convert");
    args.extend(["--to", "euler", "30", "20", "10"]);
    let back = numbers(&ok(&args));
    assert!(max_gap(&back, &[30.0, 20.0, 10.0]) <= 1e-13, "{back:?}");
}

/// README recipe: Unreal's FRotator(pitch, yaw, roll) is `--seq ZYX --angle-order=-y,z,-x -d`
/// (pitch and roll counted the other way, in a left-handed frame); Unreal's row-vector matrix is
/// the passive one; in ROS axes it agrees with CARLA's bridge.
#[test]
fn unreal_rotators_agree_with_unreal_and_carla() {
    let reading = [
        "convert",
        "--columns",
        "pitch,yaw,roll",
        "--from",
        "euler",
        "--seq",
        "ZYX",
        "--angle-order=-y,z,-x",
        "-d",
    ];
    let expected = rows("unreal_rotator.csv");
    let got = through(
        "unreal_rotator.csv",
        &[&reading[..], &["--to", "matrix", "--passive"]].concat(),
    );
    assert_eq!(got.len(), expected.len());
    for (g, e) in got.iter().zip(&expected) {
        assert!(max_gap(g, &e[3..12]) <= ENGINE, "{e:?}: {g:?}");
    }
    let quats = rows("unreal_rotator_quat.csv");
    let got = through(
        "unreal_rotator_quat.csv",
        &[&reading[..], &["--to", "xyzw"]].concat(),
    );
    for (g, e) in got.iter().zip(&quats) {
        assert!(quat_gap(g, &e[3..]) <= ENGINE, "{e:?}: {g:?}");
    }
    // CARLA: roll, −pitch, −yaw about ROS's axes (FLU), R = Rz(yaw)·Ry(pitch)·Rx(roll).
    let ros = through(
        "unreal_rotator.csv",
        &[&reading[..], &["--to", "matrix", "--axes", "unreal:ros"]].concat(),
    );
    for (g, e) in ros.iter().zip(&expected) {
        let (roll, pitch, yaw) = (e[12], e[13], e[14]);
        let m = product(product(rz(yaw), ry(pitch)), rx(roll));
        // (The reference's own sines of angles up to 6 rad are off by an ulp or two.)
        assert!(max_gap(g, &flat(m)) <= 4e-15, "{e:?}: {g:?}");
    }
    // And back to the rotator's values.
    let back = numbers(&ok(&[
        "convert",
        "--from",
        "euler",
        "--seq",
        "ZYX",
        "--angle-order=-y,z,-x",
        "-d",
        "--to",
        "euler",
        "10",
        "20",
        "30",
    ]));
    assert!(max_gap(&back, &[10.0, 20.0, 30.0]) <= 1e-13, "{back:?}");
    let location = rows("carla_location.csv");
    let got = through(
        "carla_location.csv",
        &[
            "apply",
            "--axes",
            "unreal:ros",
            "rz:0",
            "--columns",
            "x,y,z",
        ],
    );
    for (g, e) in got.iter().zip(&location) {
        assert_eq!(g[..], e[3..], "{e:?}");
    }
}

/// README recipe: Blender's "XYZ Euler" is extrinsic xyz, in axis order: `--seq xyz -d`.
#[test]
fn blender_euler_agrees_with_blender() {
    let expected = rows("blender_euler.csv");
    let got = through(
        "blender_euler.csv",
        &[
            "convert",
            "--columns",
            "x,y,z",
            "--from",
            "euler",
            "--seq",
            "xyz",
            "-d",
            "--to",
            "matrix",
        ],
    );
    assert_eq!(got.len(), expected.len());
    for (g, e) in got.iter().zip(&expected) {
        assert!(max_gap(g, &e[3..]) <= ENGINE, "{e:?}: {g:?}");
    }
}

#[test]
fn passive_matrices_are_transposed_and_passive_poses_inverted() {
    let rz90 = "0,-1,0 1,0,0 0,0,1";
    let rz90t = ["0,1,0", "-1,0,0", "0,0,1"];
    let h = std::f64::consts::FRAC_1_SQRT_2;
    // A passive matrix C = Rᵀ reads as R.
    let mut args = vec!["convert", "--from", "matrix", "--passive", "--to", "quat"];
    args.extend(rz90t);
    assert_eq!(numbers(&ok(&args)), [h, 0.0, 0.0, h]);
    // Written passive: the transpose; a quaternion is the same numbers.
    let m = ok(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "matrix,quat",
        "--passive",
        "0.7071067811865476",
        "0",
        "0",
        "0.7071067811865476",
    ]);
    assert_eq!(
        numbers(&m),
        [0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0, h, 0.0, 0.0, h]
    );
    let _ = rz90;
    // A passive pose matrix maps world coordinates to the body's: [Rᵀ, −Rᵀt].
    let tq = [
        "1",
        "2",
        "3",
        "0.7071067811865476",
        "0",
        "0",
        "0.7071067811865476",
    ];
    let mut args = vec!["convert", "--from", "tq", "--to", "pose34", "--passive"];
    args.extend(tq);
    let got = numbers(&ok(&args));
    let want = [0., 1., 0., -2., -1., 0., 0., 1., 0., 0., 1., -3.];
    assert!(max_gap(&got, &want) <= 4.0 * EPS, "{got:?}");
    // And back.
    let text = got.iter().map(f64::to_string).collect::<Vec<_>>();
    let mut args = vec!["convert", "--from", "pose34", "--passive", "--to", "tq"];
    args.extend(text.iter().map(String::as_str));
    let back = numbers(&ok(&args));
    assert!(
        max_gap(&back, &[1.0, 2.0, 3.0, h, 0.0, 0.0, h]) <= 4.0 * EPS,
        "{back:?}"
    );
}

/// Trawny and Roumeliotis's JPL quaternion q̄ = [q₁ q₂ q₃ q₄] of L relative to G has the rotation
/// matrix C(q̄) = (2q₄² − 1)I − 2q₄⌊q×⌋ + 2qqᵀ, which maps G coordinates to L's; read in x y z w as a
/// Hamilton quaternion, the same four numbers give the active rotation of L in G, so that its passive
/// matrix is C(q̄). Composition reverses: passive C₂·C₁ for compose A B.
#[test]
fn jpl_quaternions_are_the_same_numbers_x_y_z_w() {
    let mut rng = Rng::new(7);
    for _ in 0..20 {
        let [q4, q1, q2, q3] = rng.quaternion();
        let cross = [[0.0, -q3, q2], [q3, 0.0, -q1], [-q2, q1, 0.0]];
        let v = [q1, q2, q3];
        let c: M3 = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                let id = if i == j { 1.0 } else { 0.0 };
                (2.0 * q4 * q4 - 1.0) * id - 2.0 * q4 * cross[i][j] + 2.0 * v[i] * v[j]
            })
        });
        let values = [q1, q2, q3, q4].map(|x| x.to_string());
        let mut args = vec!["convert", "--from", "xyzw", "--to", "matrix", "--passive"];
        args.extend(values.iter().map(String::as_str));
        let got = numbers(&ok(&args));
        assert!(max_gap(&got, &flat(c)) <= 1e-15, "{got:?}");
    }
    // Passive composition: compose A B with passive matrices gives C_B·C_A.
    let (a, b) = (flat(rx(0.3)), flat(rz(1.1)));
    let literal = |m: &[f64]| {
        format!(
            "matrix:{}",
            m.iter().map(f64::to_string).collect::<Vec<_>>().join(",")
        )
    };
    let got = numbers(&ok(&[
        "compose",
        "--passive",
        &literal(&a),
        &literal(&b),
        "--to",
        "matrix",
    ]));
    let want = flat(product(rz(1.1), rx(0.3)));
    assert!(max_gap(&got, &want) <= 1e-15, "{got:?}");
}

#[test]
fn frame_options_work_on_trajectories() {
    let dir = tempdir();
    let tum = dir.join("traj.tum");
    let mut rng = Rng::new(21);
    let mut text = String::from("# timestamp tx ty tz qx qy qz qw\n");
    let mut poses = Vec::new();
    for i in 0..20 {
        let [w, x, y, z] = rng.quaternion();
        let t = [
            rng.range(-5.0, 5.0),
            rng.range(-5.0, 5.0),
            rng.range(-1.0, 1.0),
        ];
        let stamp = format!("1305031102.{:06}", 175304 + 33333 * i);
        text.push_str(&format!(
            "{stamp} {} {} {} {x} {y} {z} {w}\n",
            t[0], t[1], t[2]
        ));
        poses.push((stamp, format!("{},{},{},{x},{y},{z},{w}", t[0], t[1], t[2])));
    }
    std::fs::write(&tum, &text).unwrap();
    let frames = ["--world", "enu:ned", "--body", "flu:frd"];
    let file = tum.to_str().unwrap();
    let mut args = vec!["convert", "--file", file];
    args.extend(frames);
    let out = ok(&args);
    let lines: Vec<&str> = out.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(lines.len(), 20);
    for (line, (stamp, values)) in lines.iter().zip(&poses) {
        let (got_stamp, rest) = line.split_once(' ').unwrap();
        assert_eq!(got_stamp, stamp, "timestamps byte for byte");
        let mut one = vec![
            "convert",
            "--from",
            "tq",
            "--scalar-last",
            "--to",
            "tq",
            "--scalar-last",
            values,
        ];
        one.extend(frames);
        assert_eq!(numbers(rest), numbers(&ok(&one)), "{line}");
    }
    // KITTI and EuRoC, and the other commands.
    let kitti = run(&[
        "convert",
        "--file",
        file,
        "-o",
        "kitti",
        "--axes",
        "ros:opencv",
    ])
    .success();
    assert_eq!(stdout(&kitti).lines().count(), 20);
    assert!(stderr(&kitti).contains("KITTI output has none"));
    let euroc = ok(&[
        "convert", "--file", file, "-o", "euroc", "--body", "ros:frd",
    ]);
    assert_eq!(euroc.lines().filter(|l| !l.starts_with('#')).count(), 20);
    for command in [
        vec!["invert", "--file", file, "--axes", "ros:opencv"],
        vec![
            "compose", "-", "rz:90deg", "--file", file, "--world", "enu:ned",
        ],
        vec!["check", "--file", file, "--axes", "unity:ros"],
    ] {
        let out = ok(&command);
        assert_eq!(
            out.lines().filter(|l| !l.starts_with('#')).count(),
            20,
            "{command:?}"
        );
    }
    let a = run(&["diff", "-", "rz:0", "--file", file, "--axes", "unity:ros"]).success();
    assert_eq!(stdout(&a).lines().count(), 20);
    assert!(stderr(&a).contains("timestamps of the TUM input are dropped"));
    // A KITTI file written passive holds the inverse poses ([C, −C t]), as rot invert writes them.
    let passive = run(&["convert", "--file", file, "-o", "kitti", "--passive"]).success();
    let inverse = run(&["invert", "--file", file, "-o", "kitti"]).success();
    assert_eq!(stdout(&passive), stdout(&inverse));
    // And with an angle order, t-euler text by axis.
    let by_axis = ok(&[
        "convert",
        "--file",
        file,
        "--to",
        "t-euler",
        "--seq",
        "zxy",
        "--angle-order",
        "xyz",
        "-o",
        "text",
        "-q",
    ]);
    assert_eq!(by_axis.lines().count(), 20);
    // --axes A:B then --axes B:A gives the file back.
    let there = dir.join("there.tum");
    std::fs::write(
        &there,
        ok(&["convert", "--file", file, "--axes", "unity:ros"]),
    )
    .unwrap();
    let back = ok(&[
        "convert",
        "--file",
        there.to_str().unwrap(),
        "--axes",
        "ros:unity",
    ]);
    for (a, b) in back.lines().zip(text.lines()).skip(1) {
        let (a, b) = (numbers(a), numbers(b));
        assert_eq!(a[..4], b[..4], "stamp and translation exact");
        assert!(quat_gap(&a[4..], &b[4..]) <= 2.0 * EPS, "{a:?} {b:?}");
    }
}

#[test]
fn frame_options_say_what_is_wrong() {
    let err = |args: &[&str]| stderr(&run(args).code(2));
    let e = err(&[
        "convert", "--from", "quat", "--to", "quat", "--world", "flu:ned", "1", "0", "0", "0",
    ]);
    assert!(
        e.contains("FLU is a body frame (F/B, L/R, U/D) and NED a world frame"),
        "{e}"
    );
    let e = err(&[
        "convert", "--from", "quat", "--to", "quat", "--body", "flu:ruf", "1", "0", "0", "0",
    ]);
    assert!(
        e.contains("--body FLU:RUF turns a right-handed frame into a left-handed one"),
        "{e}"
    );
    let e = err(&[
        "convert", "--from", "quat", "--to", "quat", "--body", "fbu:flu", "1", "0", "0", "0",
    ]);
    assert!(e.contains("F and B point along one line"), "{e}");
    let e = err(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "quat",
        "--body",
        "opnecv:ros",
        "1",
        "0",
        "0",
        "0",
    ]);
    assert!(e.contains("did you mean opencv?"), "{e}");
    let e = err(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "quat",
        "--axes",
        "unity:ros",
        "--world",
        "enu:ned",
        "1",
        "0",
        "0",
        "0",
    ]);
    assert!(e.contains("cannot be used with"), "{e}");
    let e = err(&[
        "convert",
        "--from",
        "euler",
        "--seq",
        "ZXZ",
        "--angle-order",
        "xyz",
        "--to",
        "quat",
        "1",
        "2",
        "3",
    ]);
    assert!(e.contains("the sequence ZXZ turns about twice"), "{e}");
    let e = err(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "euler",
        "--seq",
        "zxz",
        "--angle-order",
        "xyz",
        "1",
        "0",
        "0",
        "0",
    ]);
    assert!(e.contains("the sequence zxz turns about twice"), "{e}");
    let e = err(&[
        "convert",
        "--from",
        "ypr",
        "--to",
        "quat",
        "--angle-order",
        "xxz",
        "1",
        "2",
        "3",
    ]);
    assert!(e.contains("give x, y and z once each"), "{e}");
}

#[test]
fn angle_order_is_for_euler_and_refused_where_names_say_the_order() {
    let refused = |args: &[&str], input: &str| stderr(&piped(args, input).code(2));
    // The names of CSV columns and JSON keys say the order.
    let e = refused(
        &[
            "convert",
            "--from",
            "euler",
            "--to",
            "quat",
            "--angle-order",
            "xyz",
        ],
        "yaw,pitch,roll\n1,2,3\n",
    );
    assert!(
        e.contains("name the values in the order of --angle-order with --columns"),
        "{e}"
    );
    let e = refused(
        &[
            "convert",
            "--from",
            "euler",
            "--to",
            "quat",
            "--angle-order",
            "xyz",
        ],
        "{\"ypr\": [1, 2, 3]}\n",
    );
    assert!(e.contains("with --key"), "{e}");
    let e = refused(
        &["convert", "--to", "euler", "--angle-order", "xyz"],
        "qw,qx,qy,qz\n1,0,0,0\n",
    );
    assert!(e.contains("would mislabel; write text (-o text)"), "{e}");
    // ypr, rpy and the sequences' names keep their own order: an --angle-order none takes is refused.
    let e = refused(
        &["convert", "--to", "quat", "--angle-order", "xyz"],
        "yaw,pitch,roll\n1,2,3\n",
    );
    assert!(e.contains("is for the forms euler and t-euler (in --seq), which this run neither reads nor writes"), "{e}");
    let e = stderr(
        &run(&[
            "convert",
            "--from",
            "ypr",
            "--to",
            "rpy",
            "--angle-order",
            "xyz",
            "1",
            "2",
            "3",
        ])
        .code(2),
    );
    assert!(e.contains("neither reads nor writes"), "{e}");
    // Named by the user, in the order of --angle-order: read as it says; ypr written in its own order.
    let by_axis = piped(
        &[
            "convert",
            "--from",
            "euler",
            "--columns",
            "x,y,z",
            "--angle-order",
            "xyz",
            "--to",
            "ypr",
            "-d",
            "-o",
            "text",
        ],
        "x,y,z\n30,20,10\n",
    )
    .success();
    let got = numbers(&stdout(&by_axis));
    assert!(max_gap(&got, &[10.0, 20.0, 30.0]) <= 1e-13, "{got:?}");
    let out = stdout(
        &piped(
            &[
                "convert",
                "--to",
                "euler",
                "--angle-order",
                "xyz",
                "-d",
                "-o",
                "text",
            ],
            "qw,qx,qy,qz\n1,0,0,0\n",
        )
        .success(),
    );
    assert_eq!(out, "0 0 0\n");
    // euler: literals take the order too.
    let a = ok(&[
        "compose",
        "euler:10deg,20deg,30deg",
        "--angle-order",
        "xyz",
        "--to",
        "quat",
    ]);
    let b = ok(&[
        "convert", "--from", "ypr", "-d", "--to", "quat", "30", "20", "10",
    ]);
    assert!(quat_gap(&numbers(&a), &numbers(&b)) <= 2.0 * EPS, "{a} {b}");
}

/// Values made from a rotation in one reading, and the known rotation as a full quaternion.
fn known_quat(args: &[&str], values: &[String]) -> String {
    let mut all = vec!["convert"];
    all.extend_from_slice(args);
    all.extend(["--to", "quat"]);
    all.extend(values.iter().map(String::as_str));
    format!(
        "quat:{}",
        numbers(&ok(&all))
            .iter()
            .map(f64::to_string)
            .collect::<Vec<_>>()
            .join(",")
    )
}

/// The readings `rot identify` prints: each line's spellings.
fn identified(values: &[String], known: &str) -> Vec<Vec<String>> {
    let mut args = vec!["identify"];
    args.extend(values.iter().map(String::as_str));
    args.extend(["--as", known]);
    ok_or_note(&args)
        .lines()
        .map(|l| {
            let reading = l.split_once(" rad ").unwrap().1.trim();
            let reading = reading.split("  (translation").next().unwrap();
            let reading = reading.split("  (and ").next().unwrap();
            reading.split("  = ").map(String::from).collect()
        })
        .collect()
}

/// The output of a successful identify (which may note on stderr that several readings fit).
fn ok_or_note(args: &[&str]) -> String {
    stdout(&run(args).success())
}

#[test]
fn identify_finds_every_euler_reading() {
    let mut rng = Rng::new(5);
    for seq in [
        "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ", "xyz",
        "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz",
    ] {
        let proper = seq.as_bytes()[0].eq_ignore_ascii_case(&seq.as_bytes()[2]);
        for degrees in [false, true] {
            for by_axis in [false, true] {
                if by_axis && proper {
                    continue;
                }
                let middle = if proper {
                    rng.range(30.0, 150.0)
                } else {
                    rng.range(-60.0, 60.0)
                };
                let angles = [rng.range(-170.0, 170.0), middle, rng.range(-170.0, 170.0)];
                let values: Vec<String> = angles
                    .iter()
                    .map(|a| {
                        if degrees {
                            format!("{a:.4}")
                        } else {
                            format!("{:.6}", a.to_radians())
                        }
                    })
                    .collect();
                let mut reading = vec!["--from", "euler", "--seq", seq];
                if by_axis && !seq.eq_ignore_ascii_case("xyz") {
                    reading.extend(["--angle-order", "xyz"]);
                }
                if degrees {
                    reading.push("-d");
                }
                let known = known_quat(&reading, &values);
                let lines = identified(&values, &known);
                let want = format!("rot convert {}", reading.join(" "));
                assert_eq!(lines.len(), 1, "{want}: {lines:?}");
                assert!(lines[0].contains(&want), "{want}: {lines:?}");
            }
        }
    }
}

#[test]
fn identify_finds_quaternion_orders_matrices_passive_values_and_inverses() {
    let mut rng = Rng::new(9);
    let q = rng.quaternion();
    let known = format!("quat:{}", q.map(|c| c.to_string()).join(","));
    let text = |v: &[f64]| v.iter().map(|x| format!("{x:.7}")).collect::<Vec<_>>();
    let [w, x, y, z] = q;
    let check = |values: Vec<String>, want: &str| {
        let lines = identified(&values, &known);
        assert_eq!(lines.len(), 1, "{want}: {lines:?}");
        assert!(lines[0].iter().any(|r| r == want), "{want}: {lines:?}");
    };
    check(text(&[w, x, y, z]), "rot convert --from quat");
    check(text(&[x, y, z, w]), "rot convert --from quat --scalar-last");
    check(text(&[w, -x, -y, -z]), "rot invert --from quat");
    let m = numbers(&ok(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "matrix",
        &known[5..],
    ]));
    check(text(&m), "rot convert --from matrix");
    check(
        text(&flat(transpose(matrix(&m)))),
        "rot convert --from matrix --passive",
    );
    check(
        text(&flat(transpose(matrix(&m)))),
        "rot invert --from matrix",
    );
    let rotvec = numbers(&ok(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "rotvec",
        "-d",
        &known[5..],
    ]));
    check(text(&rotvec), "rot convert --from rotvec -d");
    // Poses: a translation and a quaternion, w last.
    let known_pose = format!("tq:1,2,3,{}", q.map(|c| c.to_string()).join(","));
    let values = text(&[1.0, 2.0, 3.0, x, y, z, w]);
    let lines = identified(&values, &known_pose);
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert_eq!(lines[0][0], "rot convert --from tq --scalar-last");
}

#[test]
fn identify_narrows_down_with_more_pairs_and_says_when_it_cannot() {
    // A rotation about z alone fits many sequences: identify says so.
    let a = run(&["identify", "30", "0", "0", "--as", "rz:30deg"]).success();
    let lines = stdout(&a).lines().count();
    assert!(lines > 3, "{}", stdout(&a));
    assert!(
        stderr(&a).contains("readings fit the pair: it cannot tell them apart"),
        "{}",
        stderr(&a)
    );
    // A second pair about all three axes leaves one reading.
    let pairs = "a,b,c,qw,qx,qy,qz\n\
                 30,0,0,0.9659258262890683,0.2588190451025208,0,0\n\
                 30,20,10,0.9515485246437887,0.2392983377447304,0.18930785741200007,0.03813457647485014\n";
    let a = piped(&["identify"], pairs).success();
    let out = stdout(&a);
    assert_eq!(out.lines().count(), 1, "{out}");
    assert!(
        out.contains("rot convert --from euler --seq xyz -d"),
        "{out}"
    );
    assert_eq!(stderr(&a), "");
    // JSON pairs.
    let json = "{\"values\": [30, 20, 10], \"quat\": [0.9515485246437887, 0.2392983377447304, 0.18930785741200007, 0.03813457647485014]}\n";
    let out = stdout(&piped(&["identify"], json).success());
    assert!(
        out.contains("rot convert --from euler --seq xyz -d"),
        "{out}"
    );
}

#[test]
fn identify_fails_when_nothing_fits_and_on_bad_input() {
    let a = run(&["identify", "30", "20", "10", "--as", "quat:0.5,0.5,0.5,0.5"]).code(1);
    let e = stderr(&a);
    assert!(
        e.contains("no reading of the 3 values gives the known rotation within 0.2 rad (what the digits given allow; --tolerance widens it); the nearest:"),
        "{e}"
    );
    // Four decimals fit to about 1e-4; --tolerance widens it.
    let known = "quat:0.9515,0.2393,0.1893,0.0381";
    let out = stdout(&run(&["identify", "30", "20", "10", "--as", known]).success());
    assert!(out.starts_with("7.084e-5"), "{out}");
    run(&[
        "identify",
        "30",
        "20",
        "10",
        "--as",
        known,
        "--tolerance",
        "1e-5",
    ])
    .code(1);
    let e = stderr(&run(&["identify", "1", "2", "3", "4", "5", "--as", "rz:0"]).code(2));
    assert!(e.contains("5 values are no form of rot's"), "{e}");
    let e = stderr(&run(&["identify", "1", "2", "3"]).code(2));
    assert!(e.contains("--as LITERAL is needed"), "{e}");
    let e = stderr(&piped(&["identify"], "1 2 3\n").code(2));
    assert!(e.contains("rot identify reads pairs from CSV"), "{e}");
    let e = stderr(&piped(&["identify"], "a,name,qw,qx,qy,qz\n1,x,1,0,0,0\n").code(1));
    assert!(e.contains("column name"), "{e}");
}

/// Passive and by-axis values are the active ones moved, to the bit: a passive matrix is the
/// transpose, a passive pose matrix the inverse pose, Euler angles by axis the sequence's angles
/// placed and negated; and each reads back as the rotation it was written from.
#[test]
fn passive_and_by_axis_values_are_the_others_moved_to_the_bit() {
    let mut rng = Rng::new(31);
    for _ in 0..16 {
        let q = rng.quaternion();
        let tq = format!(
            "{},{},{},{}",
            rng.range(-9.0, 9.0),
            rng.range(-9.0, 9.0),
            rng.range(-9.0, 9.0),
            q.map(|c| c.to_string()).join(",")
        );
        let get = |args: &[&str]| {
            numbers(&ok(
                &[&["convert", "--from", "tq"], args, &[tq.as_str()]].concat()
            ))
        };
        let active = get(&["--to", "matrix", "--rotation-only"]);
        let passive = get(&["--to", "matrix", "--rotation-only", "--passive"]);
        assert_eq!(passive, flat(transpose(matrix(&active))));
        let inverse = numbers(&ok(&["invert", "--from", "tq", "--to", "pose34", &tq]));
        assert_eq!(get(&["--to", "pose34", "--passive"]), inverse);
        let seq = get(&["--to", "euler", "--seq", "zxy", "--rotation-only"]);
        let by_axis = get(&[
            "--to",
            "euler",
            "--seq",
            "zxy",
            "--angle-order=-y,z,-x",
            "--rotation-only",
        ]);
        // zxy's angles are about z, x, y; by axis -y,z,-x: −y, z, −x.
        assert_eq!(by_axis, [0.0 - seq[2], seq[0], 0.0 - seq[1]]);
        // Read back with the same options: the same rotation.
        let text: Vec<String> = by_axis.iter().map(f64::to_string).collect();
        let mut args = vec![
            "convert",
            "--from",
            "euler",
            "--seq",
            "zxy",
            "--angle-order=-y,z,-x",
            "--to",
            "quat",
        ];
        args.extend(text.iter().map(String::as_str));
        let back = numbers(&ok(&args));
        let want = get(&["--to", "quat", "--rotation-only"]);
        assert!(quat_gap(&back, &want) <= 4.0 * EPS, "{back:?} {want:?}");
    }
}

#[test]
fn identify_finds_signed_orders_colmap_order_degrees_and_frames() {
    // Unreal's FRotator(10, 20, 30): pitch and roll counted the other way.
    let known = known_quat(
        &[
            "--from",
            "euler",
            "--seq",
            "ZYX",
            "--angle-order=-y,z,-x",
            "-d",
        ],
        &["10".into(), "20".into(), "30".into()],
    );
    let values: Vec<String> = ["10", "20", "30"].map(String::from).to_vec();
    let lines = identified(&values, &known);
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert!(
        lines[0]
            .iter()
            .any(|r| r.contains("--angle-order=-y,z,-x -d")),
        "{lines:?}"
    );
    // COLMAP's QW QX QY QZ TX TY TZ of a world-to-camera pose.
    let colmap = ["0.7071068", "0", "0.7071068", "0", "1", "2", "3"]
        .map(String::from)
        .to_vec();
    let out = stdout(
        &run(&[
            &["identify"],
            &colmap.iter().map(String::as_str).collect::<Vec<_>>()[..],
            &[
                "--as",
                "tq:3,-2,-1,0.7071067811865476,0,-0.7071067811865476,0",
            ],
        ]
        .concat())
        .success(),
    );
    assert!(
        out.contains("rot invert --from tq (the values are the quaternion, then the translation"),
        "{out}"
    );
    // A stream's known angles in degrees (-d), named by --from and --columns.
    let csv = "a,b,c,k1,k2,k3\n30,20,10,10,20,30\n";
    let out = stdout(
        &piped(
            &["identify", "-d", "--from", "ypr", "--columns", "k1,k2,k3"],
            csv,
        )
        .success(),
    );
    assert!(
        out.contains("rot convert --from euler --seq xyz -d"),
        "{out}"
    );
    // Unity values, known as a ROS rotation: --axes unity:ros re-expresses each reading.
    let ros = ok(&[
        "convert",
        "--from",
        "euler",
        "--seq",
        "zxy",
        "--angle-order",
        "xyz",
        "-d",
        "--axes",
        "unity:ros",
        "--to",
        "xyzw",
        "30",
        "20",
        "10",
    ]);
    let known = format!(
        "xyzw:{}",
        numbers(&ros)
            .iter()
            .map(f64::to_string)
            .collect::<Vec<_>>()
            .join(",")
    );
    let out = stdout(
        &run(&[
            "identify",
            "30",
            "20",
            "10",
            "--axes",
            "unity:ros",
            "--as",
            &known,
        ])
        .success(),
    );
    assert!(out.contains("--seq zxy --angle-order xyz -d"), "{out}");
}

/// `invert` re-expresses the pose it writes: COLMAP's world-to-camera pose becomes camera-to-world
/// with the camera's axes changed by --body (S_w T⁻¹ S_bᵀ).
#[test]
fn invert_re_expresses_the_inverse() {
    let csv = "image_id,qw,qx,qy,qz,tx,ty,tz,name\n1,0.7071067811865476,0,0.7071067811865476,0,1,2,3,a.jpg\n";
    let out = stdout(
        &piped(
            &[
                "invert",
                "--body",
                "opencv:opengl",
                "--to",
                "pose34",
                "-o",
                "text",
            ],
            csv,
        )
        .success(),
    );
    let m = numbers(&out);
    // Camera-to-world: R = Ry(−90°), centre (3, −2, −1); OpenGL's camera axes: columns 2 and 3 negated.
    let want = [0., 0., 1., 3., 0., -1., 0., -2., 1., 0., 0., -1.];
    assert!(max_gap(&m, &want) <= 4.0 * EPS, "{m:?}");
}

mod properties {
    use proptest::prelude::*;
    use rot::frame::{Change, Frames};
    use rot::rotation::{Pose, QuatSign, Rotation};

    /// Every axis convention of one kind: three letters of different directions.
    fn conventions(world: bool) -> Vec<String> {
        let pairs: [[char; 2]; 3] = if world {
            [['E', 'W'], ['N', 'S'], ['U', 'D']]
        } else {
            [['F', 'B'], ['L', 'R'], ['U', 'D']]
        };
        let mut all = Vec::new();
        for p in [
            [0, 1, 2],
            [0, 2, 1],
            [1, 0, 2],
            [1, 2, 0],
            [2, 0, 1],
            [2, 1, 0],
        ] {
            for signs in 0..8 {
                all.push((0..3).map(|i| pairs[p[i]][(signs >> i) & 1]).collect());
            }
        }
        all
    }

    fn change() -> impl Strategy<Value = (String, String)> {
        any::<bool>().prop_flat_map(|world| {
            let c = conventions(world);
            (prop::sample::select(c.clone()), prop::sample::select(c))
        })
    }

    fn rotation() -> impl Strategy<Value = Rotation> {
        prop::array::uniform4(-1.0f64..1.0)
            .prop_filter("not zero", |q| q.iter().map(|x| x * x).sum::<f64>() > 1e-3)
            .prop_map(|q| Rotation::from_quat(q, f64::INFINITY).unwrap().rotation)
    }

    fn quat_gap(a: &Rotation, b: &Rotation) -> f64 {
        let (a, b) = (a.to_quat(QuatSign::Positive), b.to_quat(QuatSign::Positive));
        (0..4).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max)
    }

    fn axes(a: &str, b: &str) -> Frames {
        let c: Change = format!("{a}:{b}").parse().unwrap();
        Frames::new(None, None, Some(c)).unwrap()
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]

        /// --axes A:B then --axes B:A gives back the pose: the translation exactly, the rotation
        /// within an ulp or two.
        #[test]
        fn there_and_back_is_the_identity((a, b) in change(), r in rotation(), t in prop::array::uniform3(-1e3f64..1e3)) {
            let pose = Pose::new(r, t);
            let back = axes(&b, &a).pose(&axes(&a, &b).pose(&pose));
            prop_assert_eq!(back.translation, t);
            prop_assert!(quat_gap(&back.rotation, &r) <= 2.0 * f64::EPSILON, "{a}:{b}");
        }

        /// S R₁ R₂ Sᵀ = (S R₁ Sᵀ)(S R₂ Sᵀ), and the same for poses.
        #[test]
        fn changes_commute_with_composition((a, b) in change(), r1 in rotation(), r2 in rotation(), t1 in prop::array::uniform3(-10f64..10.0), t2 in prop::array::uniform3(-10f64..10.0)) {
            let f = axes(&a, &b);
            let (p1, p2) = (Pose::new(r1, t1), Pose::new(r2, t2));
            let whole = f.pose(&p1.compose(&p2));
            let parts = f.pose(&p1).compose(&f.pose(&p2));
            prop_assert!(quat_gap(&whole.rotation, &parts.rotation) <= 4.0 * f64::EPSILON, "{a}:{b}");
            for i in 0..3 {
                prop_assert!((whole.translation[i] - parts.translation[i]).abs() <= 1e-14, "{a}:{b}");
            }
        }
    }
}
