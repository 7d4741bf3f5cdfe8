//! `rot`: convert and compose 3D rotations exactly.
pub mod form;
pub mod rotation;
pub mod value;
