//! Any bytes as a share link: decoding never panics, always yields a valid scenario, and the
//! decoded scenario's own link decodes cleanly back to it.
#![no_main]

use libfuzzer_sys::fuzz_target;
use smclab_core::share::{decode, encode};

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let d = decode(&text);
    assert!(d.scenario.validate().is_ok());
    let again = decode(&encode(&d.scenario));
    assert!(again.rejected.is_empty());
    assert_eq!(again.scenario, d.scenario);
});
