//! The messages between ranks: a case and a result in a fixed little-endian layout, every
//! number as its bit pattern (so a result arrives bit for bit as computed), every string
//! and list prefixed by its length.

use super::super::{Case, CaseResult};

/// Bytes being written.
#[derive(Default)]
struct Out(Vec<u8>);

impl Out {
    fn u64(&mut self, x: u64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    fn f64(&mut self, x: f64) {
        self.u64(x.to_bits());
    }
    fn str(&mut self, s: &str) {
        self.u64(s.len() as u64);
        self.0.extend_from_slice(s.as_bytes());
    }
    /// `None` as 0, `Some(x)` as 1 then `x`.
    fn opt(&mut self, x: Option<u64>) {
        match x {
            None => self.0.push(0),
            Some(x) => {
                self.0.push(1);
                self.u64(x);
            }
        }
    }
}

/// Bytes being read; every read checks that the bytes are there.
struct In<'a>(&'a [u8]);

impl In<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], String> {
        if self.0.len() < n {
            return Err(format!("{} bytes missing", n - self.0.len()));
        }
        let (head, tail) = self.0.split_at(n);
        self.0 = tail;
        Ok(head)
    }
    fn u64(&mut self) -> Result<u64, String> {
        let b = self.take(8)?;
        Ok(u64::from_le_bytes(b.try_into().expect("8 bytes")))
    }
    fn usize(&mut self) -> Result<usize, String> {
        usize::try_from(self.u64()?).map_err(|e| e.to_string())
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
    /// A length, checked against the bytes left (each item takes at least `min` bytes), so
    /// that a corrupt length cannot ask for a huge allocation.
    fn len(&mut self, min: usize) -> Result<usize, String> {
        let n = self.usize()?;
        match n.checked_mul(min.max(1)) {
            Some(b) if b <= self.0.len() => Ok(n),
            _ => Err(format!("a length of {n} with {} bytes left", self.0.len())),
        }
    }
    fn str(&mut self) -> Result<String, String> {
        let n = self.len(1)?;
        String::from_utf8(self.take(n)?.to_vec()).map_err(|e| e.to_string())
    }
    fn opt(&mut self) -> Result<Option<u64>, String> {
        match self.take(1)?[0] {
            0 => Ok(None),
            1 => self.u64().map(Some),
            b => Err(format!("an option tagged {b}")),
        }
    }
    fn bool(&mut self) -> Result<bool, String> {
        match self.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("a flag of {b}")),
        }
    }
    fn end(&self) -> Result<(), String> {
        match self.0.len() {
            0 => Ok(()),
            n => Err(format!("{n} bytes left over")),
        }
    }
}

/// A case: its index, then its `(name, value)` pairs.
pub(super) fn encode_case(c: &Case) -> Vec<u8> {
    let mut o = Out::default();
    o.u64(c.index() as u64);
    o.u64(c.values().len() as u64);
    for (n, v) in c.values() {
        o.str(n);
        o.str(v);
    }
    o.0
}

/// The case [`encode_case`] wrote.
pub(super) fn decode_case(bytes: &[u8]) -> Result<Case, String> {
    let mut i = In(bytes);
    let index = i.usize()?;
    let n = i.len(16)?;
    let values = (0..n)
        .map(|_| Ok((i.str()?, i.str()?)))
        .collect::<Result<Vec<_>, String>>()?;
    i.end()?;
    Ok(Case::new(index, values))
}

/// A result, every field of [`CaseResult`].
pub(super) fn encode_result(r: &CaseResult) -> Vec<u8> {
    let mut o = Out::default();
    o.u64(r.index as u64);
    o.str(&r.status);
    o.0.push(u8::from(r.success));
    o.opt(r.objective.map(f64::to_bits));
    o.opt(r.iterations.map(|n| n as u64));
    o.f64(r.seconds);
    o.str(&r.message);
    o.u64(r.outputs.len() as u64);
    for (n, x) in &r.outputs {
        o.str(n);
        o.f64(*x);
    }
    o.u64(r.timeseries.len() as u64);
    for (n, xs) in &r.timeseries {
        o.str(n);
        o.u64(xs.len() as u64);
        for x in xs {
            o.f64(*x);
        }
    }
    o.opt(r.warm_from.map(|n| n as u64));
    o.0
}

/// The result [`encode_result`] wrote.
pub(super) fn decode_result(bytes: &[u8]) -> Result<CaseResult, String> {
    let mut i = In(bytes);
    let index = i.usize()?;
    let status = i.str()?;
    let success = i.bool()?;
    let objective = i.opt()?.map(f64::from_bits);
    let iterations = i.opt()?.map(|n| n as usize);
    let seconds = i.f64()?;
    let message = i.str()?;
    let n = i.len(16)?;
    let outputs = (0..n)
        .map(|_| Ok((i.str()?, i.f64()?)))
        .collect::<Result<Vec<_>, String>>()?;
    let n = i.len(16)?;
    let timeseries = (0..n)
        .map(|_| {
            let name = i.str()?;
            let m = i.len(8)?;
            let xs = (0..m)
                .map(|_| i.f64())
                .collect::<Result<Vec<_>, String>>()?;
            Ok((name, xs))
        })
        .collect::<Result<Vec<_>, String>>()?;
    let warm_from = i.opt()?.map(|n| n as usize);
    i.end()?;
    Ok(CaseResult {
        index,
        status,
        success,
        objective,
        iterations,
        seconds,
        message,
        outputs,
        timeseries,
        warm_from,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every field survives the trip bit for bit, including a NaN's payload, -0.0 and
    /// subnormals, and a truncated or padded message is refused.
    #[test]
    fn a_result_and_a_case_survive_the_wire_bit_for_bit() {
        let odd = [
            f64::from_bits(0x7ff8_0000_dead_beef),
            -0.0,
            f64::MIN_POSITIVE / 3.0,
            1.801_603_131_656_8,
        ];
        let r = CaseResult {
            index: 7,
            status: "optimal".into(),
            success: true,
            objective: Some(odd[3]),
            iterations: Some(13),
            seconds: 0.25,
            message: "Optimal Solution Found: é".into(),
            outputs: vec![("t_f".into(), odd[0]), ("x".into(), odd[1])],
            timeseries: vec![("phase0.x".into(), odd.to_vec()), ("e".into(), vec![])],
            warm_from: Some(3),
        };
        let bytes = encode_result(&r);
        let back = decode_result(&bytes).unwrap();
        let bits = |r: &CaseResult| {
            r.outputs
                .iter()
                .map(|(_, x)| x.to_bits())
                .chain(
                    r.timeseries
                        .iter()
                        .flat_map(|(_, xs)| xs.iter().map(|x| x.to_bits())),
                )
                .collect::<Vec<_>>()
        };
        assert_eq!(bits(&back), bits(&r));
        assert_eq!(
            back.objective.map(f64::to_bits),
            r.objective.map(f64::to_bits)
        );
        assert_eq!(
            (
                back.index,
                &back.status,
                back.success,
                back.iterations,
                &back.message
            ),
            (r.index, &r.status, r.success, r.iterations, &r.message)
        );
        assert_eq!((back.warm_from, back.seconds), (r.warm_from, r.seconds));
        let failed = CaseResult::failed(2, "panic", 0.5, "boom".into());
        assert_eq!(decode_result(&encode_result(&failed)).unwrap(), failed);
        assert!(decode_result(&bytes[..bytes.len() - 1]).is_err());
        let mut padded = bytes.clone();
        padded.push(0);
        assert!(decode_result(&padded).is_err());

        let c = Case::new(41, [("x_f", "5.5"), ("v0", "1e-3")]);
        assert_eq!(decode_case(&encode_case(&c)).unwrap(), c);
        // A corrupt count (2^60 pairs) is refused, not allocated.
        let mut bad = encode_case(&c);
        bad[8..16].copy_from_slice(&(1u64 << 60).to_le_bytes());
        assert!(decode_case(&bad).is_err());
    }
}
