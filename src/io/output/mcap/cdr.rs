//! A little-endian CDR serializer (the encoding of ROS 2 messages in rosbag2 and MCAP).
//!
//! Plain (XCDR1) CDR as ROS 2's default middleware writes it: a 4-byte encapsulation
//! header `00 01 00 00` (CDR, little endian), then the fields in order, each primitive
//! aligned to its own size (8 for `float64`) counted from the end of the header; strings
//! as a `uint32` length that includes the terminating NUL, the bytes and the NUL;
//! sequences as a `uint32` element count and the elements; fixed arrays without a count.
//! Only what our messages need is here; it is small enough not to warrant a dependency.

/// A CDR message being written.
///
/// ```
/// use pathmodes::io::mcap::CdrWriter;
/// let mut w = CdrWriter::new();
/// w.u8(1);
/// w.f64(2.0); // aligned to 8 after the header: 7 bytes of padding
/// w.string("ab");
/// let bytes = w.finish();
/// assert_eq!(&bytes[..4], &[0, 1, 0, 0]);
/// assert_eq!(bytes.len(), 4 + 1 + 7 + 8 + 4 + 3);
/// assert_eq!(&bytes[24..27], b"ab\0");
/// ```
#[derive(Clone, Debug)]
pub struct CdrWriter {
    buf: Vec<u8>,
}

/// The encapsulation header of little-endian plain CDR.
const CDR_LE: [u8; 4] = [0x00, 0x01, 0x00, 0x00];

impl Default for CdrWriter {
    fn default() -> Self {
        Self::new()
    }
}

impl CdrWriter {
    /// An empty message (just the encapsulation header).
    pub fn new() -> Self {
        Self {
            buf: CDR_LE.to_vec(),
        }
    }

    /// Pad with zeros so that the next byte's offset after the header is a multiple of
    /// `n`.
    fn align(&mut self, n: usize) {
        while !(self.buf.len() - CDR_LE.len()).is_multiple_of(n) {
            self.buf.push(0);
        }
    }

    /// A `uint8` (also `byte` and `char`).
    pub fn u8(&mut self, v: u8) {
        self.buf.push(v);
    }

    /// A `bool` (one byte, 0 or 1).
    pub fn bool(&mut self, v: bool) {
        self.buf.push(u8::from(v));
    }

    /// An `int32`.
    pub fn i32(&mut self, v: i32) {
        self.align(4);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    /// A `uint32`.
    pub fn u32(&mut self, v: u32) {
        self.align(4);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    /// A `float32`.
    pub fn f32(&mut self, v: f32) {
        self.align(4);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    /// A `float64`.
    pub fn f64(&mut self, v: f64) {
        self.align(8);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    /// A `string`: length with the NUL, bytes, NUL.
    pub fn string(&mut self, s: &str) {
        self.seq_len(s.len() + 1);
        self.buf.extend_from_slice(s.as_bytes());
        self.buf.push(0);
    }

    /// The element count that starts a sequence (`T[]`); the caller writes the elements.
    ///
    /// # Panics
    /// If `n` does not fit in a `uint32` (no message of ours comes near 4 G elements).
    pub fn seq_len(&mut self, n: usize) {
        let n = u32::try_from(n).expect("a CDR sequence holds fewer than 2^32 elements");
        self.u32(n);
    }

    /// A `float64[]`.
    pub fn f64_seq(&mut self, values: &[f64]) {
        self.seq_len(values.len());
        for &v in values {
            self.f64(v);
        }
    }

    /// A `string[]`.
    pub fn string_seq<S: AsRef<str>>(&mut self, values: &[S]) {
        self.seq_len(values.len());
        for v in values {
            self.string(v.as_ref());
        }
    }

    /// The serialized message, header included.
    pub fn finish(self) -> Vec<u8> {
        self.buf
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alignment_counts_from_the_end_of_the_header() {
        let mut w = CdrWriter::new();
        w.bool(true);
        w.i32(-2);
        w.u8(7);
        w.f32(1.5);
        w.f64(0.25);
        let b = w.finish();
        // bool at 0, int32 at 4, uint8 at 8, float32 at 12, float64 at 16 (offsets after
        // the 4-byte header).
        assert_eq!(b.len(), 4 + 24);
        assert_eq!(&b[4..5], &[1]);
        assert_eq!(&b[8..12], &(-2i32).to_le_bytes());
        assert_eq!(b[12], 7);
        assert_eq!(&b[16..20], &1.5f32.to_le_bytes());
        assert_eq!(&b[20..28], &0.25f64.to_le_bytes());
    }

    #[test]
    fn an_empty_string_is_a_length_of_one_and_a_nul() {
        let mut w = CdrWriter::new();
        w.string("");
        w.f64_seq(&[]);
        assert_eq!(
            w.finish(),
            vec![0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
        );
    }
}
