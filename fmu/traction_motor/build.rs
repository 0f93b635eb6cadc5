include!("../build_header.rs");
