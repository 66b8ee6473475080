//! What a built library exports and imports, checked before it goes into an FMU: exactly the 34
//! fmi2 functions on every platform, only system DLLs on Windows, both architectures and their
//! minimum macOS versions in the universal macOS library.

use std::path::Path;

use particle_drag_fmu::fmi2::EXPORTED;

use particle_drag_packaging::Platform;

use crate::platform;

/// The DLLs a Windows FMU may import: Windows' own (no MinGW runtime DLL, no MSVC runtime).
const WINDOWS_SYSTEM_DLLS: [&str; 8] = [
    "api-ms-win-core-synch-l1-2-0.dll",
    "bcryptprimitives.dll",
    "kernel32.dll",
    "msvcrt.dll",
    "ntdll.dll",
    "userenv.dll",
    "ws2_32.dll",
    "advapi32.dll",
];

/// Refuses `library` of `platform` unless it exports exactly [`EXPORTED`] (and, per platform,
/// imports only system DLLs or carries both macOS architectures at their minimum versions).
pub fn check(platform: Platform, library: &Path) -> Result<(), String> {
    let at = |why: String| format!("{} ({}): {why}", library.display(), platform.name());
    match platform {
        Platform::Linux64 | Platform::Aarch64 => {
            let table = run("objdump", &["-T"], library)?;
            exports_verdict(&elf_exports(&table)).map_err(at)
        }
        Platform::Win64 => {
            let headers = run(LLVM_OBJDUMP, &["-p"], library)?;
            exports_verdict(&pe_exports(&headers)).map_err(at)?;
            let foreign: Vec<&str> = pe_imports(&headers)
                .into_iter()
                .filter(|dll| !WINDOWS_SYSTEM_DLLS.contains(&dll.to_ascii_lowercase().as_str()))
                .collect();
            if foreign.is_empty() {
                Ok(())
            } else {
                Err(at(format!("imports non-system DLLs [{}]", foreign.join(", "))))
            }
        }
        Platform::Darwin64 => {
            for (arch, min) in platform::MACOS_MIN {
                let arch = if arch == "aarch64" { "arm64" } else { arch };
                let flag = format!("--arch={arch}");
                let trie = run(LLVM_OBJDUMP, &["--macho", &flag, "--exports-trie"], library)?;
                exports_verdict(&macho_exports(&trie)).map_err(|why| at(format!("{arch}: {why}")))?;
                let headers = run(LLVM_OBJDUMP, &["--macho", &flag, "--private-headers"], library)?;
                match macho_minimum(&headers) {
                    Some(found) if found == min => {}
                    found => return Err(at(format!("{arch}: minimum macOS {found:?}, wanted {min}"))),
                }
            }
            Ok(())
        }
    }
}

/// Debian's llvm-objdump (any version) reads PE and Mach-O files.
const LLVM_OBJDUMP: &str = "llvm-objdump";

/// What `program args library` prints.
fn run(program: &str, args: &[&str], library: &Path) -> Result<String, String> {
    let library = library.display().to_string();
    let argv: Vec<&str> = args.iter().copied().chain([library.as_str()]).collect();
    platform::output(program, &argv)
        .map_err(|e| format!("{program} {} failed (binutils, llvm: scripts/setup installs them): {e}", argv.join(" ")))
}

/// The defined dynamic symbols of an `objdump -T` table: functions and objects in a section
/// other than `*UND*`.
pub fn elf_exports(table: &str) -> Vec<&str> {
    table
        .lines()
        .filter(|l| (l.contains(" DF ") || l.contains(" DO ")) && !l.contains("*UND*"))
        .filter_map(|l| l.split_whitespace().last())
        .collect()
}

/// The names of an `llvm-objdump -p` export table (`ordinal  0xRVA  name` rows).
fn pe_exports(headers: &str) -> Vec<&str> {
    let table = headers.split("Export Table:").nth(1).unwrap_or("");
    table
        .lines()
        .map(|l| l.split_whitespace().collect::<Vec<_>>())
        .filter_map(|words| match words.as_slice() {
            [ordinal, rva, name] if ordinal.parse::<u32>().is_ok() && rva.starts_with("0x") => Some(*name),
            _ => None,
        })
        .collect()
}

/// The DLLs an `llvm-objdump -p` listing imports.
fn pe_imports(headers: &str) -> Vec<&str> {
    headers.lines().filter_map(|l| l.trim().strip_prefix("DLL Name: ")).collect()
}

/// The names of an `llvm-objdump --macho --exports-trie` listing, without Mach-O's leading `_`.
fn macho_exports(trie: &str) -> Vec<&str> {
    trie.lines()
        .filter_map(|l| {
            let mut words = l.split_whitespace();
            let address = words.next()?;
            let name = words.next()?;
            address.starts_with("0x").then(|| name.strip_prefix('_').unwrap_or(name))
        })
        .collect()
}

/// The minimum macOS version of a Mach-O file's `--private-headers`: `minos` of
/// LC_BUILD_VERSION, or `version` of LC_VERSION_MIN_MACOSX.
fn macho_minimum(headers: &str) -> Option<&str> {
    let mut lines = headers.lines().map(str::trim);
    while let Some(line) = lines.next() {
        if line == "cmd LC_BUILD_VERSION" {
            return lines.find_map(|l| l.strip_prefix("minos ")).map(str::trim);
        }
        if line == "cmd LC_VERSION_MIN_MACOSX" {
            return lines.find_map(|l| l.strip_prefix("version ")).map(str::trim);
        }
    }
    None
}

/// Whether `exported` is exactly [`EXPORTED`], and if not, what is extra and what is missing.
pub fn exports_verdict(exported: &[&str]) -> Result<(), String> {
    let extra: Vec<&str> = exported.iter().copied().filter(|s| !EXPORTED.contains(s)).collect();
    let missing: Vec<&str> = EXPORTED.iter().copied().filter(|s| !exported.contains(s)).collect();
    if extra.is_empty() && missing.is_empty() {
        return Ok(());
    }
    Err(format!(
        "must export exactly the {} fmi2 functions, but also exports [{}] and lacks [{}]",
        EXPORTED.len(),
        extra.join(", "),
        missing.join(", ")
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An `objdump -T` table of a library exporting `names` (and importing two libc symbols).
    fn table(names: &[&str]) -> String {
        let mut t = String::from("\nlibx.so:     file format elf64-x86-64\n\nDYNAMIC SYMBOL TABLE:\n");
        t += "0000000000000000      DF *UND*\t0000000000000000 (GLIBC_2.2.5) free\n";
        t += "0000000000000000  w   D  *UND*\t0000000000000000  Base        __gmon_start__\n";
        for (i, n) in names.iter().enumerate() {
            t += &format!("{:016x} g    DF .text\t0000000000000006  Base        {n}\n", 0x11000 + 16 * i);
        }
        t
    }

    #[test]
    fn the_34_functions_pass_and_anything_more_or_less_is_refused_by_name() {
        assert_eq!(exports_verdict(&elf_exports(&table(&EXPORTED))), Ok(()));
        let mut more = EXPORTED.to_vec();
        more.push("callback_log");
        let e = exports_verdict(&elf_exports(&table(&more))).unwrap_err();
        assert!(e.contains("also exports [callback_log] and lacks []"), "{e}");
        let e = exports_verdict(&elf_exports(&table(&EXPORTED[1..]))).unwrap_err();
        assert!(e.contains("lacks [fmi2GetTypesPlatform]"), "{e}");
        // An exported data object counts too.
        let object = table(&EXPORTED) + "0000000000020000 g    DO .data\t0000000000000008  Base        some_table\n";
        assert!(exports_verdict(&elf_exports(&object)).unwrap_err().contains("[some_table]"));
    }

    #[test]
    fn reads_the_pe_and_mach_o_listings_of_llvm_objdump() {
        let pe = "The Import Tables:\n  lookup 0025e0a8 time 00000000 fwd 00000000 name 0025e8c8 addr 0025e3b8\n\n    \
                  DLL Name: KERNEL32.dll\n    vma:  Hint/Ord Member-Name Bound-To\n\n    DLL Name: libgcc_s_seh-1.dll\n\
                  Export Table:\n DLL name: particle_drag_fmu.dll\n Ordinal base: 1\n Ordinal      RVA  Name\n       \
                  1  0x1b0c0  callback_log\n       2  0xe4810  fmi2DoStep\n";
        assert_eq!(pe_exports(pe), ["callback_log", "fmi2DoStep"]);
        assert_eq!(pe_imports(pe), ["KERNEL32.dll", "libgcc_s_seh-1.dll"]);
        let trie = "x.dylib:\n\nExports trie:\n0x000B9190  _callback_log\n0x00001000  _fmi2DoStep\n";
        assert_eq!(macho_exports(trie), ["callback_log", "fmi2DoStep"]);
        let arm = "Load command 8\n      cmd LC_BUILD_VERSION\n  cmdsize 32\n platform macos\n       sdk 11.0\n     minos 11.0\n";
        let intel = "Load command 8\n      cmd LC_VERSION_MIN_MACOSX\n  cmdsize 16\n  version 10.12\n      sdk 10.12\n";
        assert_eq!(macho_minimum(arm), Some("11.0"));
        assert_eq!(macho_minimum(intel), Some("10.12"));
        assert_eq!(macho_minimum("Load command 1\n cmd LC_UUID\n"), None);
    }
}
