//! Build script of dymos-cli.
//!
//! With both pure-Rust backends compiled in, the `dymos` binary (and this package's test
//! binaries) link two copies of feral's `#[no_mangle]` C API (`feral_factor`, ...): pounce-rs
//! brings feral 0.22 and ripopt brings feral 0.5. Nothing calls those C symbols, so the
//! linker may keep either copy (see dymos-nlp's crate docs, "Linking both pure-Rust
//! backends"). A build script's link arguments do not propagate, so this package repeats
//! dymos-nlp's flag.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let on = |f: &str| std::env::var_os(format!("CARGO_FEATURE_{f}")).is_some();
    if on("POUNCE") && on("RIPOPT") {
        let target_env = std::env::var("CARGO_CFG_TARGET_ENV").unwrap_or_default();
        let target_os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
        if target_env == "msvc" {
            println!("cargo:rustc-link-arg=/FORCE:MULTIPLE");
        } else if target_os != "macos" && target_os != "ios" {
            println!("cargo:rustc-link-arg=-Wl,--allow-multiple-definition");
        }
    }
}
