//! FMI 2.0's FMU states: the generic ones ([`crate::fmi::state`]) in the format `SHBRFMU2`,
//! whose buffer carries no structural parameters.

use crate::codec::Format;
#[cfg(test)]
use crate::{
    codec::CodecError,
    fmi::Model,
    fmi2::instance::{Simulation, VERSION},
};

/// The serialized FMU state's format. Its version changes with these fields and with the
/// model's (the exported model's own and those of the bearing snapshot it embeds): a build
/// reads only its own version. The unit test below ties the version to the fields.
pub(crate) const FORMAT: Format = Format {
    name: "ShellBearing FMU state",
    magic: b"SHBRFMU2",
    version: 7,
};

/// Serializes `sim` of a bundle whose GUID is `guid`.
#[cfg(test)]
pub(crate) fn serialize<M: Model>(sim: &Simulation<M>, guid: &str) -> Vec<u8> {
    crate::fmi::state::serialize(sim, guid, &VERSION)
}

/// Restores a simulation serialized by [`serialize`] for the instance whose model is
/// `template` and whose GUID is `guid`.
#[cfg(test)]
pub(crate) fn deserialize<M: Model>(
    bytes: &[u8],
    template: &M,
    guid: &str,
) -> Result<Simulation<M>, CodecError> {
    crate::fmi::state::deserialize(bytes, |_| Ok(template.clone()), guid, &VERSION)
}

#[cfg(test)]
mod tests {
    use super::super::functions::Exported;
    use super::super::instance::Instance;
    use super::super::tests::callbacks;
    use super::*;
    use crate::codec::layout;
    use crate::fmi::model::NoLog;

    /// [`FORMAT`]'s version and its fields: the version of the bearing snapshot the model's
    /// fields embed, then the kinds of the fields in order, the runs over the bundle's
    /// variables in units of V (their number).
    const LAYOUT: (u32, &str) = (
        7,
        "bearing snapshot 7, bytes u8 (f64 flag)×2 f64×4 flag f64 bytes count (u8 u64)×V flag×2 \
         f64×8 flag f64×3 flag f64 f64s flag f64×56 u64×2 f64×2 count×7 flag f64×2 count flag \
         f64×2 count flag f64s flags×2 f64s count (f64 f64s)×2 flag f64×6 flags×2 (flag f64s)×2 \
         f64×2V+2 flag f64×56 u64×2 f64×2 count×7 flag f64×2 count flag f64×2 count flag f64s \
         flags×2 f64s count (f64 f64s)×2 flag f64×6 flags×2 flag f64s flag",
    );

    #[test]
    fn the_fields_written_are_those_of_the_format_version() {
        // The exported model inside an internal step past the communication point, with
        // its coefficients: every optional field of the model is there.
        let model = Exported::instantiate(None, &NoLog).unwrap();
        let mut inst = Instance::new("layout", callbacks(), false, model, "{guid}".into());
        let variables = crate::fmu::into_step_ahead(&mut inst);
        serialize(&inst.sim, inst.guid());
        let found = format!(
            "bearing snapshot {}, {}",
            crate::bearing::SNAPSHOT_FORMAT.version,
            layout::last(Some(variables))
        );
        layout::check(&FORMAT, &found, LAYOUT, "src/fmi2/state.rs");
    }
}
