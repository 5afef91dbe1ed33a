//! The `curvelab` command.

fn main() {
    println!("curvelab {}", env!("CARGO_PKG_VERSION"));
}
