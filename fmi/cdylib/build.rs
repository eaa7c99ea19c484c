//! The build script of each model's library (`fmu/export/*`): it exports the FMI functions and nothing else:
//! the symbols of the C code it links (fmi-sys's importer-side logger, `callback_log`) stay local. The version script
//! works with GNU ld and with zig's lld.

fn main() {
    let map = std::path::Path::new(&std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets it"))
        .join("../../../fmi/cdylib/exports.map");
    println!("cargo:rerun-if-changed={}", map.display());
    println!("cargo:rustc-cdylib-link-arg=-Wl,--version-script={}", map.display());
}
