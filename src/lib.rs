//! `rot`: convert and compose 3D rotations exactly.
pub mod cli;
pub mod cmd;
pub mod diag;
pub mod form;
pub mod format;
pub mod io;
pub mod rotation;
pub mod value;
