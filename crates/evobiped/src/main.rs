//! `evobiped`: the command-line front end.

fn main() {
    println!("evobiped {}", env!("CARGO_PKG_VERSION"));
}
