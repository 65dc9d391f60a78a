//! FMU states (FMI 2.0.4 §2.1.8): a saved [`Simulation`], and its serialized form.
//!
//! The serialized form is this layer's own header and fields, then [`Bearing::to_bytes`]
//! (which carries its own version and checksum), then a CRC-32 of everything before it:
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `SHBRFMU2` |
//! | 4 | format version ([`FORMAT_VERSION`]), little-endian like every number here |
//! | 8 | total length in bytes |
//! | 4 + n | the GUID of the bundle (length-prefixed UTF-8) |
//! | 1 | phase |
//! | 8, 1 + 8, 8 | start time, stop time (flag, value), current time |
//! | 1 + 8 + 4 + n | failure (flag, last successful time, reason) |
//! | 1 | film alarm as last reported |
//! | 4 + 9·m | parameter and input values (type tag, 8 bytes) by value reference |
//! | 1 + 8 + n | the bearing (flag, length, `Bearing::to_bytes`) |
//! | 4 | CRC-32 (IEEE) of all the bytes before it |
//!
//! A buffer that is truncated, foreign, of another version, altered, or for another bundle is
//! refused with a message, never trusted.

use crate::bearing::Bearing;

use super::instance::{Phase, Simulation, StepFailure};
use super::variables::{Scalar, VarType, VariableTable};

/// The first bytes of every serialized state.
pub const MAGIC: &[u8; 8] = b"SHBRFMU2";
/// The version of the layout above.
pub const FORMAT_VERSION: u32 = 1;

/// A saved FMU state: what an `fmi2FMUstate` points at.
#[derive(Debug, Clone)]
pub struct FmuState {
    /// The simulation at the time it was saved.
    pub sim: Simulation,
}

/// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320).
pub fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = 0xFFFF_FFFFu32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            let mask = (crc & 1).wrapping_neg();
            crc = (crc >> 1) ^ (0xEDB8_8320 & mask);
        }
    }
    !crc
}

/// Serializes `sim` of a bundle whose GUID is `guid`.
pub fn serialize(sim: &Simulation, guid: &str) -> Vec<u8> {
    let mut out = Vec::with_capacity(4096);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&0u64.to_le_bytes()); // total length, patched below
    put_bytes(&mut out, guid.as_bytes());
    out.push(sim.phase.tag());
    out.extend_from_slice(&sim.start_time.to_bits().to_le_bytes());
    out.push(u8::from(sim.stop_time.is_some()));
    out.extend_from_slice(&sim.stop_time.unwrap_or(0.0).to_bits().to_le_bytes());
    out.extend_from_slice(&sim.time.to_bits().to_le_bytes());
    out.push(u8::from(sim.failure.is_some()));
    let (last, reason) = match &sim.failure {
        Some(f) => (f.last_successful_time, f.reason.as_str()),
        None => (0.0, ""),
    };
    out.extend_from_slice(&last.to_bits().to_le_bytes());
    put_bytes(&mut out, reason.as_bytes());
    out.push(u8::from(sim.film_alarm));
    out.extend_from_slice(&(sim.values.len() as u32).to_le_bytes());
    for value in &sim.values {
        let (tag, bits) = match *value {
            Scalar::Real(v) => (0u8, v.to_bits()),
            Scalar::Integer(v) => (1, i64::from(v) as u64),
            Scalar::Boolean(v) => (2, u64::from(v)),
        };
        out.push(tag);
        out.extend_from_slice(&bits.to_le_bytes());
    }
    match &sim.bearing {
        Some(b) => {
            out.push(1);
            let bytes = b.to_bytes();
            out.extend_from_slice(&(bytes.len() as u64).to_le_bytes());
            out.extend_from_slice(&bytes);
        }
        None => out.push(0),
    }
    let total = (out.len() + 4) as u64;
    out[12..20].copy_from_slice(&total.to_le_bytes());
    let crc = crc32(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

fn put_bytes(out: &mut Vec<u8>, bytes: &[u8]) {
    out.extend_from_slice(&(bytes.len() as u32).to_le_bytes());
    out.extend_from_slice(bytes);
}

/// Reads fields off a byte slice; every read checks the length.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&end| end <= self.bytes.len())
            .ok_or_else(|| {
                format!(
                    "the state is truncated (at byte {}, {n} more needed)",
                    self.at
                )
            })?;
        let slice = &self.bytes[self.at..end];
        self.at = end;
        Ok(slice)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
    fn flag(&mut self) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            other => Err(format!("byte {} is {other}, not a flag", self.at - 1)),
        }
    }
    fn bytes(&mut self) -> Result<&'a [u8], String> {
        let n = self.u32()? as usize;
        self.take(n)
    }
}

/// Restores a simulation serialized by [`serialize`] for the bundle of `table` and `guid`.
/// `bytes` may be longer than the state (the rest is ignored), never shorter.
pub fn deserialize(bytes: &[u8], table: &VariableTable, guid: &str) -> Result<Simulation, String> {
    if bytes.len() < MAGIC.len() + 4 + 8 {
        return Err(format!(
            "{} bytes are too few for a ShellBearing FMU state",
            bytes.len()
        ));
    }
    if &bytes[..8] != MAGIC {
        return Err("not a ShellBearing FMU state (wrong magic bytes)".into());
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
    if version != FORMAT_VERSION {
        return Err(format!(
            "the state has format version {version}; this binary reads version {FORMAT_VERSION}"
        ));
    }
    let total = u64::from_le_bytes(bytes[12..20].try_into().expect("8 bytes"));
    if total > bytes.len() as u64 || total < 24 {
        return Err(format!(
            "the state declares {total} bytes but {} were given",
            bytes.len()
        ));
    }
    let bytes = &bytes[..total as usize];
    let (body, crc) = bytes.split_at(bytes.len() - 4);
    if crc32(body) != u32::from_le_bytes(crc.try_into().expect("4 bytes")) {
        return Err("the state's checksum does not match: the buffer was altered".into());
    }
    let mut r = Reader {
        bytes: body,
        at: 20,
    };
    let found_guid = r.bytes()?;
    if found_guid != guid.as_bytes() {
        return Err(format!(
            "the state belongs to the bundle with GUID {}, not to this one ({guid})",
            String::from_utf8_lossy(found_guid)
        ));
    }
    let phase_tag = r.u8()?;
    let phase = Phase::from_tag(phase_tag).ok_or(format!("unknown phase tag {phase_tag}"))?;
    let start_time = r.f64()?;
    let has_stop = r.flag()?;
    let stop = r.f64()?;
    let time = r.f64()?;
    let failed = r.flag()?;
    let last = r.f64()?;
    let reason = String::from_utf8(r.bytes()?.to_vec()).map_err(|_| "reason is not UTF-8")?;
    let film_alarm = r.flag()?;
    let count = r.u32()? as usize;
    if count != table.variables().len() {
        return Err(format!(
            "the state has {count} values; this bundle has {} variables",
            table.variables().len()
        ));
    }
    let mut values = Vec::with_capacity(count);
    for v in table.variables() {
        let tag = r.u8()?;
        let bits = r.u64()?;
        let value = match (tag, v.var_type) {
            (0, VarType::Real) => Scalar::Real(f64::from_bits(bits)),
            (1, VarType::Integer) => Scalar::Integer(
                i32::try_from(bits as i64).map_err(|_| format!("`{}` out of range", v.name))?,
            ),
            (2, VarType::Boolean) if bits <= 1 => Scalar::Boolean(bits == 1),
            _ => return Err(format!("the value of `{}` has the wrong type", v.name)),
        };
        values.push(value);
    }
    let bearing = if r.flag()? {
        let n = usize::try_from(r.u64()?).map_err(|_| "bearing length out of range")?;
        let bearing = Bearing::from_bytes(r.take(n)?)
            .map_err(|e| format!("the bearing's state cannot be restored: {e}"))?;
        if bearing.shells() != table.shells() {
            return Err(format!(
                "the bearing has {} shells; this bundle has {}",
                bearing.shells(),
                table.shells()
            ));
        }
        Some(bearing)
    } else {
        None
    };
    if r.at != body.len() {
        return Err(format!(
            "{} unexpected bytes after the state",
            body.len() - r.at
        ));
    }
    Ok(Simulation {
        phase,
        values,
        start_time,
        stop_time: has_stop.then_some(stop),
        time,
        bearing,
        failure: failed.then_some(StepFailure {
            last_successful_time: last,
            reason,
        }),
        film_alarm,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::model_description::guid;

    #[test]
    fn crc32_of_the_check_string() {
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
    }

    #[test]
    fn a_state_without_bearing_round_trips_and_damage_is_caught() {
        let table = VariableTable::new(4, 21);
        let g = guid(&table);
        let mut sim = Simulation::new(&table);
        sim.start_time = 0.25;
        sim.stop_time = Some(1.0);
        sim.time = 0.5;
        sim.failure = Some(StepFailure {
            last_successful_time: 0.375,
            reason: "100% broken".into(),
        });
        let bytes = serialize(&sim, &g);
        let back = deserialize(&bytes, &table, &g).unwrap();
        assert_eq!(serialize(&back, &g), bytes);
        assert_eq!(back.failure, sim.failure);
        assert_eq!(back.values, sim.values);

        for i in [0, 9, 13, 30, bytes.len() / 2, bytes.len() - 1] {
            let mut bad = bytes.clone();
            bad[i] ^= 0x40;
            assert!(
                deserialize(&bad, &table, &g).is_err(),
                "flip at {i} accepted"
            );
        }
        for n in [0, 7, 20, bytes.len() - 1] {
            assert!(
                deserialize(&bytes[..n], &table, &g).is_err(),
                "{n} bytes accepted"
            );
        }
        let other = VariableTable::new(3, 11);
        let e = deserialize(&bytes, &other, &guid(&other)).unwrap_err();
        assert!(e.contains("GUID"), "{e}");
        // Longer buffers are fine.
        let mut long = bytes.clone();
        long.extend_from_slice(&[0; 16]);
        assert!(deserialize(&long, &table, &g).is_ok());
    }
}
