//! Lists the GPU adapters wgpu sees and opens the one lucent would pick.
//!
//! `cargo run -p lucent-gpu --example adapters -- [--backend vulkan|gl]`
//! exits with status 1 when there is none, which `cargo xtask test` uses to
//! decide which backends to test.

use lucent_gpu::{AdapterRequest, GpuContext, available_adapters};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let request = match args.as_slice() {
        [flag, backend] if flag == "--backend" => AdapterRequest::from_option_or_env(Some(backend)),
        [] => AdapterRequest::from_env(),
        _ => {
            eprintln!("usage: adapters [--backend vulkan|gl]");
            std::process::exit(2);
        }
    };
    let request = request.unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(2);
    });
    for a in available_adapters(request.backends) {
        println!("found   {a}");
    }
    match GpuContext::headless(&request) {
        Ok(ctx) => println!("chosen  {}", ctx.describe()),
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
}
