//! `rot` converts and composes 3D rotations exactly: rotation matrices, quaternions, axis-angle pairs,
//! rotation vectors and Euler angles in all twelve sequences, intrinsic and extrinsic.
//!
//! The library is what the `rot` command line is built on, and usable on its own. The conventions are
//! those of the command (see `docs/conventions.md`): rotations are active, quaternions are `[w, x, y, z]`
//! with the Hamilton product, Euler sequences are spelt as in scipy (`ZYX` intrinsic, `xyz` extrinsic).
//!
//! ```
//! use rot::rotation::{Angle, AngleUnit, EulerSequence, QuatSign, Rotation};
//! use std::f64::consts::FRAC_1_SQRT_2;
//!
//! // Yaw 90°, pitch 0, roll 0: a quarter turn about z, exact in every form.
//! let d = Angle::degrees;
//! let r = Rotation::from_euler(EulerSequence::ZYX, [d(90.0), d(0.0), d(0.0)])?;
//! assert_eq!(r.to_quat(QuatSign::Positive), [FRAC_1_SQRT_2, 0.0, 0.0, FRAC_1_SQRT_2]);
//! assert_eq!(r.to_matrix(), [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
//! assert_eq!(r.to_axis_angle(AngleUnit::Degrees), ([0.0, 0.0, 1.0], 90.0));
//!
//! // A matrix printed to 4 decimals: accepted with a warning, and replaced by its nearest rotation.
//! let (r, warning) = Rotation::from_matrix(
//!     [[0.0, -1.0, 0.0], [1.0, 0.0001, 0.0], [0.0, 0.0, 1.0]],
//!     1e-5,
//! )?;
//! assert!(warning.is_some());
//! let [w, x, y, z] = r.to_quat(QuatSign::Positive);
//! assert!((w - z).abs() < 1e-4 && x == 0.0 && y == 0.0);
//! # Ok::<(), rot::rotation::RotationError>(())
//! ```
//!
//! Modules: [`rotation`] is the core and the only place with rotation mathematics; [`form`] reads and
//! writes the values of each form; [`value`] parses numbers with units; [`mod@format`] prints them;
//! [`io`], [`diag`], [`cli`] and [`cmd`] make the command line.
#![warn(missing_docs)]

pub mod cli;
pub mod cmd;
pub mod diag;
pub mod form;
pub mod format;
pub mod io;
pub mod literal;
pub mod rotation;
pub mod value;
