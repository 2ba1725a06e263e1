//! Renders the rough clay scene through lucent's forward renderer and
//! writes it as a PNG: `cargo run -p lucent-example-oren-nayar -- OUT.png [ROUGHNESS]`.

use lucent_gpu::{AdapterRequest, ForwardRenderer, GpuContext, RenderTarget};

fn main() {
    let mut args = std::env::args().skip(1);
    let out = args.next().unwrap_or_else(|| "oren-nayar.png".into());
    let roughness = match args.next().map(|s| s.parse::<f64>()) {
        None => 0.6,
        Some(Ok(r)) if (0.0..=1.6).contains(&r) => r,
        Some(_) => {
            eprintln!("oren-nayar: ROUGHNESS must be a number of radians from 0 to 1.6");
            std::process::exit(2);
        }
    };
    if let Err(e) = run(&out, roughness) {
        eprintln!("oren-nayar: {e}");
        std::process::exit(2);
    }
}

fn run(out: &str, roughness: f64) -> Result<(), Box<dyn std::error::Error>> {
    let ctx = GpuContext::headless(&AdapterRequest::from_env()?)?;
    let target = RenderTarget::new(&ctx, 256, 256)?;
    let image = ForwardRenderer::new(&ctx, target.format()).render_to_image(
        &ctx,
        &lucent_example_oren_nayar::scene(roughness)?,
        &target,
    )?;
    // Written whole or not at all, and a full disk is an error, not "wrote".
    let mut png = std::io::Cursor::new(Vec::new());
    image.write_to(&mut png, image::ImageFormat::Png)?;
    lucent_file::write_atomically(out.as_ref(), |w| std::io::Write::write_all(w, png.get_ref()))?;
    println!("wrote {out} (roughness {roughness} rad) on {}", ctx.describe());
    Ok(())
}
