//! The FMU binaries load on old Linux and export the FMI API only: no symbol needs a glibc newer than 2.17
//! (manylinux2014: Ubuntu 20.04, Debian 11, RHEL 7 to 9), and every symbol they define for others is an FMI
//! function. Read with binutils' `objdump -T`; fmpy and libcosim run these same binaries in the other tests.

use agv_tests::abi::fmu_binary;
use std::process::Command;

/// (glibc versions required, names exported) of a shared library.
fn dynamic_symbols(path: &std::path::Path) -> (Vec<(u32, u32)>, Vec<String>) {
    let out = Command::new("objdump").arg("-T").arg(path).output().expect("objdump (binutils) runs");
    assert!(out.status.success(), "objdump -T {}: {}", path.display(), String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    let mut versions = Vec::new();
    let mut exported = Vec::new();
    for line in text.lines() {
        if let Some(at) = line.find("GLIBC_") {
            let version: String = line[at + 6..].chars().take_while(|c| c.is_ascii_digit() || *c == '.').collect();
            let mut parts = version.split('.').map(|p| p.parse::<u32>().unwrap_or(0));
            versions.push((parts.next().unwrap_or(0), parts.next().unwrap_or(0)));
        }
        let fields: Vec<&str> = line.split_whitespace().collect();
        // Defined global symbols: "ADDRESS g DF .text SIZE VERSION NAME".
        if fields.len() >= 6 && fields[1] == "g" && !line.contains("*UND*") {
            exported.push(fields[fields.len() - 1].to_string());
        }
    }
    (versions, exported)
}

#[test]
fn the_fmu_binaries_need_glibc_2_17_at_most_and_export_only_fmi_functions() {
    for model in ["AgvController", "AgvPlant"] {
        for version in ["2.0", "3.0"] {
            let (versions, exported) = dynamic_symbols(&fmu_binary(version, model));
            let newest = versions.iter().max().copied().unwrap_or((0, 0));
            assert!(newest <= (2, 17), "{model} FMI {version}: needs GLIBC_{}.{}", newest.0, newest.1);
            let foreign: Vec<&String> =
                exported.iter().filter(|n| !(n.starts_with("fmi2") || n.starts_with("fmi3"))).collect();
            assert!(foreign.is_empty(), "{model} FMI {version} exports {foreign:?}");
            assert!(
                exported.iter().filter(|n| n.starts_with("fmi2")).count() >= 34,
                "{model} FMI {version}: {exported:?}"
            );
        }
    }
}
