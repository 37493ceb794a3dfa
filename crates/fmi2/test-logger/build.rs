//! Compiles the variadic C logger: Rust (stable) can call but not define a C-variadic function, and
//! reading the message from a non-variadic Rust callee would rely on one calling convention.
fn main() {
    println!("cargo:rerun-if-changed=c/logger.c");
    cc::Build::new()
        .file("c/logger.c")
        .warnings(true)
        .compile("fmi2_test_logger");
}
