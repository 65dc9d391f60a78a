//! FMI 3.0's instances: the generic instance ([`crate::fmi::instance`]) with this front's
//! [`VERSION`] and the host's `logMessage` callback as its logger.

pub(crate) use crate::fmi::instance::*;

use crate::codec::Format;
use crate::fmi::{Model, Version};

use super::types::{fmi3InstanceEnvironment, fmi3LogMessageCallback};

/// The serialized FMU state's format: the generic fields of [`crate::fmi::state`] with the
/// structural parameters after the instantiation token. Its version changes with these
/// fields and with the model's (those of FMI 2.0's state, the bearing snapshot's included):
/// a build reads only its own version. The unit test below ties the version to the fields.
pub(crate) const FORMAT: Format = Format {
    name: "ShellBearing FMI 3.0 FMU state",
    magic: b"SHBRFMU3",
    version: 1,
};

/// FMI 3.0 as the generic layer names it (FMI 3.0 §4.2: the states of Co-Simulation).
pub(crate) static VERSION: Version = Version {
    prefix: "fmi3",
    set_state: "fmi3SetFMUState",
    get_state: "fmi3GetFMUState",
    deserialize_state: "fmi3DeserializeFMUState",
    state_size: "fmi3SerializedFMUStateSize",
    state_argument: "FMUState",
    exit_initialization: "fmi3ExitInitializationMode",
    setup_experiment: "fmi3EnterInitializationMode",
    phases: [
        "Instantiated",
        "Initialization Mode",
        "Step Mode",
        "Step Mode after fmi3Discard (the step could not be completed: call fmi3Terminate, \
         fmi3SetFMUState or fmi3Reset)",
        "Terminated",
        "Error (after fmi3Error: call fmi3Reset, fmi3SetFMUState or fmi3FreeInstance)",
        "Configuration Mode",
    ],
    state_format: FORMAT,
    structural_in_state: true,
};

impl<M: Model> Instance<M> {
    /// A new FMI 3.0 instance in the Instantiated state, logging through `log_message`.
    pub(crate) fn new3(
        log_message: Option<fmi3LogMessageCallback>,
        environment: fmi3InstanceEnvironment,
        logging_on: bool,
        model: M,
        token: String,
    ) -> Instance<M> {
        let sink = Box::new(move |status, category: &str, message: &str| {
            super::functions::send_to_logger(log_message, environment, status, category, message)
        });
        Instance::create(&VERSION, sink, logging_on, model, token)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::codec::layout;
    use crate::fmi::model::NoLog;
    use crate::fmi3::functions::Exported;

    /// [`FORMAT`]'s version and its fields, as FMI 2.0's test has them (V the number of
    /// variables of the flat table).
    const LAYOUT: (u32, &str) = (
        1,
        "bearing snapshot 7, bytes count u64×2 u8 (f64 flag)×2 f64×4 flag f64 bytes count \
         (u8 u64)×V flag×2 f64×8 flag f64×3 flag f64 f64s flag f64×56 u64×2 f64×2 count×7 flag \
         f64×2 count flag f64×2 count flag f64s flags×2 f64s count (f64 f64s)×2 flag f64×6 \
         flags×2 (flag f64s)×2 f64×2V+2 flag f64×56 u64×2 f64×2 count×7 flag f64×2 count flag \
         f64×2 count flag f64s flags×2 f64s count (f64 f64s)×2 flag f64×6 flags×2 flag f64s flag",
    );

    #[test]
    fn the_fields_written_are_those_of_the_format_version() {
        // Configured to 6 x 11, inside an internal step past the communication point, with
        // the coefficients: every optional field is there.
        let model = Exported::instantiate(None, &NoLog).unwrap();
        let mut inst = Instance::new3(None, std::ptr::null_mut(), false, model, "{t}".into());
        inst.enter_configuration_mode().unwrap();
        inst.set_structural(0, 6).unwrap();
        inst.set_structural(1, 11).unwrap();
        inst.exit_configuration_mode().unwrap();
        let variables = crate::fmu::into_step_ahead(&mut inst);
        crate::fmi::state::serialize(&inst.sim, inst.guid(), &VERSION);
        let found = format!(
            "bearing snapshot {}, {}",
            crate::bearing::SNAPSHOT_FORMAT.version,
            layout::last(Some(variables))
        );
        layout::check(&FORMAT, &found, LAYOUT, "src/fmi3/instance.rs");
    }
}
