//! The FMI 2.0 Co-Simulation layer: the only place that sees raw pointers.
//!
//! The cdylib `libshell_bearing.so`, bundled as `binaries/linux64/ShellBearing.so` in
//! ShellBearing.fmu, exports the 34 functions of FMI 2.0 for Co-Simulation
//! ([`functions`]). Inside:
//! - [`types`]: the standard's C types;
//! - [`ffi`]: the panic boundary around every entry point and the pointer checks;
//! - [`instance`]: one instance in safe Rust: state machine, variables, fmi2DoStep, logging;
//! - [`state`]: saved FMU states and their serialized form;
//! - [`variables`]: the variable table, declared once;
//! - [`model_description`]: modelDescription.xml generated from the table, and the GUID;
//! - [`bundle`]: how N and K reach the binary, and the unpacked layout of the FMU.
//!
//! The physics is the dimensionless [`crate::Bearing`]; this layer converts to and from SI
//! with [`crate::model::scales::Scales`] (MODEL.md §6). There is no global mutable state:
//! each instance owns everything it uses, so instances may run in different threads at once.

pub mod bundle;
pub mod ffi;
pub mod functions;
pub mod instance;
pub mod model_description;
pub mod state;
pub mod types;
pub mod variables;
