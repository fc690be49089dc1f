//! The Kinetica sandbox binary.

fn main() {
    println!("kinetica-sandbox {}", env!("CARGO_PKG_VERSION"));
}
