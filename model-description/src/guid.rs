//! The GUID of a model description, derived from the rest of the file: "{" + the first 32 hex
//! digits of SHA-256 of the text with `guid=""`, formatted as a UUID, + "}". Any edit of the XML
//! gives a new GUID, so a binary built from one XML (build.rs compiles the GUID in and refuses a
//! stale one) and another XML cannot be paired by mistake. The one derivation: build.rs and the
//! `guid` tool (`cargo run -p model-description --bin guid -- check|update FILE`) use it.

/// The span of the value of the first ` guid="..."` attribute in `text`.
fn guid_span(text: &str) -> Result<(usize, usize), String> {
    let key = " guid=\"";
    let start = text.find(key).ok_or("no guid attribute")? + key.len();
    let end = start
        + text[start..]
            .find('"')
            .ok_or("unterminated guid attribute")?;
    Ok((start, end))
}

/// The GUID as written in `text`.
pub fn written(text: &str) -> Result<&str, String> {
    let (start, end) = guid_span(text)?;
    Ok(&text[start..end])
}

/// The GUID `text` should carry: derived from the file with its guid attribute blanked.
pub fn derived(text: &str) -> Result<String, String> {
    let (start, end) = guid_span(text)?;
    let blanked = format!("{}{}", &text[..start], &text[end..]);
    let digest: String = sha256::digest(blanked.as_bytes())
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect();
    let d = &digest[..32];
    Ok(format!(
        "{{{}-{}-{}-{}-{}}}",
        &d[0..8],
        &d[8..12],
        &d[12..16],
        &d[16..20],
        &d[20..32]
    ))
}

/// `text` with its guid attribute set to the derived GUID.
pub fn refreshed(text: &str) -> Result<String, String> {
    let (start, end) = guid_span(text)?;
    Ok(format!(
        "{}{}{}",
        &text[..start],
        derived(text)?,
        &text[end..]
    ))
}

/// SHA-256 (FIPS 180-4), for [`derived`].
mod sha256 {
    const K: [u32; 64] = [
        0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4,
        0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe,
        0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
        0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7,
        0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc,
        0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b,
        0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116,
        0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
        0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
        0xc67178f2,
    ];

    pub fn digest(message: &[u8]) -> [u8; 32] {
        let mut h: [u32; 8] = [
            0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab,
            0x5be0cd19,
        ];
        let mut data = message.to_vec();
        data.push(0x80);
        while data.len() % 64 != 56 {
            data.push(0);
        }
        data.extend_from_slice(&((message.len() as u64) * 8).to_be_bytes());
        for block in data.chunks(64) {
            let mut w = [0u32; 64];
            for (i, word) in block.chunks(4).enumerate() {
                w[i] = u32::from_be_bytes([word[0], word[1], word[2], word[3]]);
            }
            for i in 16..64 {
                let s0 = w[i - 15].rotate_right(7) ^ w[i - 15].rotate_right(18) ^ (w[i - 15] >> 3);
                let s1 = w[i - 2].rotate_right(17) ^ w[i - 2].rotate_right(19) ^ (w[i - 2] >> 10);
                w[i] = w[i - 16]
                    .wrapping_add(s0)
                    .wrapping_add(w[i - 7])
                    .wrapping_add(s1);
            }
            let mut v = h;
            for i in 0..64 {
                let s1 = v[4].rotate_right(6) ^ v[4].rotate_right(11) ^ v[4].rotate_right(25);
                let choice = (v[4] & v[5]) ^ (!v[4] & v[6]);
                let t1 = v[7]
                    .wrapping_add(s1)
                    .wrapping_add(choice)
                    .wrapping_add(K[i])
                    .wrapping_add(w[i]);
                let s0 = v[0].rotate_right(2) ^ v[0].rotate_right(13) ^ v[0].rotate_right(22);
                let majority = (v[0] & v[1]) ^ (v[0] & v[2]) ^ (v[1] & v[2]);
                let t2 = s0.wrapping_add(majority);
                v = [
                    t1.wrapping_add(t2),
                    v[0],
                    v[1],
                    v[2],
                    v[3].wrapping_add(t1),
                    v[4],
                    v[5],
                    v[6],
                ];
            }
            for (x, y) in h.iter_mut().zip(v) {
                *x = x.wrapping_add(y);
            }
        }
        let mut out = [0u8; 32];
        for (i, x) in h.iter().enumerate() {
            out[4 * i..4 * i + 4].copy_from_slice(&x.to_be_bytes());
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sha256_of_known_messages() {
        let hex = |m: &[u8]| -> String {
            sha256::digest(m)
                .iter()
                .map(|b| format!("{b:02x}"))
                .collect()
        };
        assert_eq!(
            hex(b""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"
        );
        assert_eq!(
            hex(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }

    #[test]
    fn a_refreshed_file_carries_its_derived_guid_and_any_edit_changes_it() {
        let text = r#"<fmiModelDescription fmiVersion="2.0" guid="{stale}" modelName="m"/>"#;
        let fresh = refreshed(text).unwrap();
        assert_eq!(written(&fresh).unwrap(), derived(text).unwrap());
        assert_eq!(derived(&fresh).unwrap(), derived(text).unwrap());
        let edited = fresh.replace("modelName=\"m\"", "modelName=\"n\"");
        assert_ne!(derived(&edited).unwrap(), derived(&fresh).unwrap());
        assert!(written("<a/>").is_err());
    }
}
