//! Build script of dymos-nlp.
//!
//! * Links system IPOPT when (and only when) the `ipopt` feature is on
//!   (`IPOPT_LIB_DIR` adds a search path).
//! * With both pure-Rust backends on, lets this package's own tests, benches and examples
//!   link: pounce-rs (through feral 0.22) and ripopt (through feral 0.5) each carry
//!   feral's `#[no_mangle]` C API (`feral_factor`, ...), and the two definitions collide.
//!   Nothing calls those C symbols (both crates call feral through Rust paths), so the
//!   linker may keep either. `rustc-link-arg` does not reach downstream crates: a binary
//!   or test crate elsewhere that links both backends needs the same flag (see
//!   `LICENSE-NOTICES.md` / the crate docs, "Linking both pure-Rust backends").

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-env-changed=IPOPT_LIB_DIR");
    let on = |f: &str| std::env::var_os(format!("CARGO_FEATURE_{f}")).is_some();
    if on("IPOPT") {
        if let Some(dir) = std::env::var_os("IPOPT_LIB_DIR") {
            println!("cargo:rustc-link-search=native={}", dir.to_string_lossy());
        }
        println!("cargo:rustc-link-lib=dylib=ipopt");
    }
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
