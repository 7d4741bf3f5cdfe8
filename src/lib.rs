//! `rot` converts and composes 3D rotations and rigid motions exactly: rotation matrices,
//! quaternions, axis-angle pairs, rotation vectors and Euler angles in all twenty-four sequences, and
//! the poses made of them, each to within a few ulp, at the singularities too.
//!
//! This library is the core the `rot` command line is built on: the [`rotation`] module, its only
//! public part. The conventions are those of the command (`docs/conventions.md`): rotations are
//! active, quaternions are `[w, x, y, z]` with the Hamilton product, Euler sequences are spelt as in
//! scipy (`ZYX` intrinsic, `xyz` extrinsic).
//!
//! The mathematics follows the note "3D Rigid Body Motion", whose sections the documentation cites
//! as § (§2.2: rotation matrices; §2.3: composition; §3.2: Euler angles; §3.3: quaternions; §A.2:
//! gimbal lock).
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
//! let reading = Rotation::from_matrix(
//!     [[0.0, -1.0, 0.0], [1.0, 0.0001, 0.0], [0.0, 0.0, 1.0]],
//!     1e-5,
//! )?;
//! assert!(reading.warning.is_some());
//! let [w, x, y, z] = reading.rotation.to_quat(QuatSign::Positive);
//! assert!((w - z).abs() < 1e-4 && x == 0.0 && y == 0.0);
//! # Ok::<(), rot::rotation::RotationError>(())
//! ```
#![warn(missing_docs)]

pub mod rotation;

// The command line and its streams: public for the binary, the fuzz targets and the tests, not part
// of the library's API.
#[doc(hidden)]
pub mod cli;
#[doc(hidden)]
pub mod cmd;
#[doc(hidden)]
pub mod codec;
#[doc(hidden)]
pub mod diag;
#[doc(hidden)]
pub mod form;
#[doc(hidden)]
pub mod format;
#[doc(hidden)]
pub mod frame;
#[doc(hidden)]
pub mod io;
#[doc(hidden)]
pub mod literal;
#[doc(hidden)]
pub mod parallel;
#[doc(hidden)]
pub mod plan;
pub mod stream;
#[doc(hidden)]
pub mod suggest;
#[doc(hidden)]
pub mod traj;
#[doc(hidden)]
pub mod value;
