//! Rays per second of the reference tracer on its benchmark scene
//! (`lucent_reference::benchmark`: a sphere on a plane, a point and a
//! directional light, hard shadows), its BVH build times, its scaling
//! over threads, and Mitsuba 3 on the same triangles in the same run.
//!
//! `cargo bench -p lucent-reference --bench rays` prints:
//! - the BVH build at 10^4, 10^5 and 10^6 triangles on 2 threads and on 1
//!   (best of three, interleaved), and the 2-thread time over `n log2 n`
//!   relative to 10^4's (1.0 is n log n growth);
//! - 256x256 at 32 samples per pixel, 10^4 triangles, prepared once
//!   (`Prepared`), on 1 and 2 threads, and on 2 with the walks forced to
//!   four lanes, and on 1 and 2 with lit points shaded one at a time
//!   (`Prepared::with_batch_shading(false)`), and on 1 with camera and
//!   shadow rays made one at a time (`Prepared::with_lane_setup(false)`),
//!   in interleaved rounds: the median rays per second (primary plus
//!   shadow) with the lowest and highest, and round by round the default
//!   width's gain over four lanes, the batch shading's over one point at a
//!   time and the rays made in lanes over one at a time;
//! - the walks alone on the same rays at the default width and at four;
//! - 1024x1024 at 1 sample, and ambient occlusion at 64 rays per pixel;
//! - where `python3 -c "import mitsuba"` works (`pip install mitsuba`),
//!   Mitsuba 3's `scalar_rgb` and `llvm_ad_rgb` variants (the latter needs
//!   a libLLVM that can lower `fmaximum`, 17 or later: Debian 12's
//!   `apt-get install libllvm19`; the bench points Dr.Jit at the newest
//!   libLLVM in the system's library folder unless `DRJIT_LIBLLVM_PATH`
//!   is set) rendering the same
//!   triangles, camera, lights and samples with its `direct` integrator,
//!   interleaved with lucent's renders, and the ratio of the medians with
//!   the range of the rounds' ratios. A variant that cannot run is
//!   reported as skipped, with why.
//!
//! `PART=build`, `render`, `walks`, `large` or `mitsuba` runs only that
//! part (the walks alone for a profiler, say); several may be given,
//! separated by commas. `PART=once` (never run otherwise) renders the
//! 256x256 x 32 scene once on one thread and prints a hash of its pixels'
//! bits: run under `valgrind --tool=cachegrind` its instruction count
//! (1.98 G at this writing; `ONCE_SPP=8` renders at 8 samples, whose beams
//! are 8 rays, instead) decides between two versions of the tracer
//! where timings on a shared machine cannot, and the hash says whether
//! they render the same bits.
//!
//! It asserts nothing: timings depend on the machine and its load.

use lucent_reference::bvh::Bvh;
use lucent_reference::glam::{DVec2, DVec3, Vec3};
use lucent_reference::{AoSettings, CameraRays, LaneWidth, Prepared, Ray, Rays4, RenderSettings, Uniform, benchmark};
use std::fmt::Write as _;
use std::path::Path;
use std::process::Command;
use std::time::Instant;

fn best_of<T>(runs: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut best = f64::INFINITY;
    let mut last = None;
    for _ in 0..runs {
        let t = Instant::now();
        let out = f();
        best = best.min(t.elapsed().as_secs_f64());
        last = Some(out);
    }
    (best, last.expect("at least one run"))
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The lowest and the highest of `v`.
fn range(v: &[f64]) -> (f64, f64) {
    (v.iter().copied().fold(f64::INFINITY, f64::min), v.iter().copied().fold(f64::NEG_INFINITY, f64::max))
}

/// Rounds of the interleaved comparisons.
const ROUNDS: usize = 5;

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("a thread pool")
}

/// Whether `PART` (a comma-separated list of parts) leaves `part` in; all
/// of them where it is unset.
fn runs(part: &str) -> bool {
    std::env::var("PART").map_or(true, |p| p.split(',').any(|p| p.trim() == part))
}

fn main() {
    println!("lucent-reference rays bench on {} threads available", rayon::current_num_threads());
    if runs("build") {
        build_times();
    }
    let scene = benchmark::scene(10_000);
    let prepared = Prepared::new(&scene).expect("a valid scene");
    let env = Uniform(DVec3::ZERO);
    println!("scene: {} triangles, 2 lights, shadows on", benchmark::triangle_count(&scene));
    println!("lane width: {:?} (LUCENT_LANES=4 forces four)", prepared.lanes());
    let settings = RenderSettings { samples_per_pixel: 32, ..RenderSettings::new(256, 256) };
    // The pools are made once, outside the timings: starting threads is
    // not rendering.
    let pools = [1, 2].map(pool);
    if std::env::var("PART").is_ok_and(|p| p.split(',').any(|p| p.trim() == "once")) {
        // `ONCE_SPP=8` (say) renders once at that sample count instead: a
        // pixel's beam is then that many rays, not a whole 32.
        let spp = std::env::var("ONCE_SPP").ok().and_then(|s| s.parse().ok()).unwrap_or(32);
        once(&prepared, &RenderSettings { samples_per_pixel: spp, ..settings }, &pools[0]);
    }
    if runs("render") {
        renders(&scene, &prepared, &settings, &pools);
    }
    if runs("walks") {
        walks_alone(&scene, &prepared, &settings, &pools[0]);
    }
    if runs("large") {
        large(&prepared, &env);
    }
    if runs("mitsuba") {
        mitsuba(&scene, &prepared);
    }
}

/// One render on one thread, its time and a hash of its pixels' bits
/// (FNV-1a): what `PART=once` runs for an instruction counter.
fn once(prepared: &Prepared, settings: &RenderSettings, one: &rayon::ThreadPool) {
    let t = Instant::now();
    let image = one.install(|| prepared.render(settings, &Uniform(DVec3::ZERO)).expect("valid settings"));
    let seconds = t.elapsed().as_secs_f64();
    let bits = image.linear.iter().flatten().map(|c| u64::from(c.to_bits()));
    let hash = bits.fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ b).wrapping_mul(0x0100_0000_01b3));
    let rays = image.stats.primary + image.stats.shadow;
    let spp = settings.samples_per_pixel;
    println!("once: 256x256 x {spp} spp on 1 thread, {rays} rays in {seconds:.3} s, pixels' bits hash {hash:016x}");
}

/// 256x256 at 32 samples on 1 and 2 threads and with each of the
/// tracer's speed-ups turned off, in interleaved rounds.
fn renders(
    scene: &lucent_scene::Scene,
    prepared: &Prepared,
    settings: &RenderSettings,
    pools: &[rayon::ThreadPool; 2],
) {
    let env = Uniform(DVec3::ZERO);

    // 256x256 at 32 samples, 1 and 2 threads, interleaved; 2 threads with
    // the walks forced to four lanes, for the eight lanes' gain; and 1 and
    // 2 with lit points shaded one at a time, for the batches' gain.
    let four = Prepared::new(scene).expect("a valid scene").with_lanes(LaneWidth::Four);
    let single = Prepared::new(scene).expect("a valid scene").with_batch_shading(false);
    let one_by_one = Prepared::new(scene).expect("a valid scene").with_lane_setup(false);
    let mut rates: [Vec<f64>; 6] = Default::default();
    let mut rays = 0;
    let runs = [
        (&pools[0], prepared),
        (&pools[1], prepared),
        (&pools[1], &four),
        (&pools[0], &single),
        (&pools[1], &single),
        (&pools[0], &one_by_one),
    ];
    for _ in 0..ROUNDS {
        for (k, (pool, prepared)) in runs.iter().enumerate() {
            let t = Instant::now();
            let image = pool.install(|| prepared.render(settings, &env).expect("valid settings"));
            let seconds = t.elapsed().as_secs_f64();
            rays = image.stats.primary + image.stats.shadow;
            rates[k].push(rays as f64 / seconds / 1e6);
        }
    }
    let gain = |a: usize, b: usize| -> Vec<f64> { rates[a].iter().zip(&rates[b]).map(|(a, b)| a / b).collect() };
    let (gains, batch_gains, mut setup_gains) = (gain(1, 2), [gain(0, 3), gain(1, 4)], gain(0, 5));
    let names = [
        "1 thread(s)",
        "2 thread(s)",
        "2 thread(s), four lanes",
        "1 thread(s), shading one point at a time",
        "2 thread(s), shading one point at a time",
        "1 thread(s), camera and shadow rays made one at a time",
    ];
    for (k, what) in names.into_iter().enumerate() {
        let (lo, hi) = range(&rates[k]);
        println!(
            "render 256x256 x 32 spp, {what}: {rays} rays, median {:.2} M rays/s (range {lo:.2} to {hi:.2}, {ROUNDS} rounds)",
            median(&mut rates[k].clone())
        );
    }
    let (lo, hi) = range(&gains);
    println!(
        "the default lanes over four, 2 threads, the same rounds: {:.3}x the rays per second (range {lo:.3} to {hi:.3})",
        median(&mut gains.clone())
    );
    for (threads, mut g) in [1, 2].into_iter().zip(batch_gains) {
        let (lo, hi) = range(&g);
        println!(
            "shading four points at a time over one at a time, {threads} thread(s), the same rounds: {:.3}x the rays \
             per second (range {lo:.3} to {hi:.3})",
            median(&mut g)
        );
    }

    let (lo, hi) = range(&setup_gains);
    println!(
        "camera and shadow rays made four at a time over one at a time, 1 thread, the same rounds: {:.3}x the rays \
         per second (range {lo:.3} to {hi:.3})",
        median(&mut setup_gains)
    );
}

/// 1024x1024 at one sample, and ambient occlusion.
fn large(prepared: &Prepared, env: &Uniform) {
    let settings = RenderSettings::new(1024, 1024);
    let (seconds, image) = best_of(3, || prepared.render(&settings, env).expect("valid settings"));
    let s = image.stats;
    let rays = s.primary + s.shadow;
    println!(
        "render 1024x1024: {} primary + {} shadow = {rays} rays in {seconds:.3} s: {:.2} M rays/s",
        s.primary,
        s.shadow,
        rays as f64 / seconds / 1e6
    );

    let ao =
        RenderSettings { ao: Some(AoSettings { samples: 64, max_distance: 2.0 }), ..RenderSettings::new(256, 256) };
    let (seconds, image) = best_of(3, || prepared.ambient_occlusion(&ao).expect("valid settings"));
    let s = image.stats;
    println!(
        "ambient occlusion 256x256, 64 rays per pixel: {} rays in {seconds:.3} s: {:.2} M rays/s",
        s.rays(),
        s.rays() as f64 / seconds / 1e6
    );
}

/// Every ray the walks take, side by side in the order and the form a
/// render walks them (a pixel's camera rays, then its shadow rays to each
/// light, each beam's rays in fours), with where each beam lies and
/// whether it asks for closest hits.
#[derive(Default)]
struct Rays {
    fours: Vec<Rays4>,
    t_min: Vec<f32>,
    t_max: Vec<f32>,
    /// Closest hits or not, the beam's rays, its fours.
    beams: Vec<(bool, std::ops::Range<usize>, std::ops::Range<usize>)>,
}

impl Rays {
    fn push(&mut self, closest: bool, beam: &[(Ray, f32)]) {
        if beam.is_empty() {
            return;
        }
        let (start, first) = (self.t_min.len(), self.fours.len());
        for four in beam.chunks(4) {
            let rows: Vec<Ray> = four.iter().map(|(r, _)| *r).collect();
            self.fours.push(Rays4::of(&rows));
        }
        for (_, t_max) in beam {
            self.t_min.push(0.0);
            self.t_max.push(*t_max);
        }
        self.beams.push((closest, start..self.t_min.len(), first..self.fours.len()));
    }

    /// Walks every beam once; the seconds it took.
    fn walk(&self, bvh: &Bvh, hits: &mut [Option<lucent_reference::bvh::Hit>], blocked: &mut [bool]) -> f64 {
        let t = Instant::now();
        for (closest, at, fours) in &self.beams {
            let (rays, lo, hi) = (&self.fours[fours.clone()], &self.t_min[at.clone()], &self.t_max[at.clone()]);
            if *closest {
                bvh.intersect_fours(rays, lo, hi, &mut hits[..at.len()]);
            } else {
                bvh.occluded_fours(rays, lo, hi, &mut blocked[..at.len()]);
            }
        }
        t.elapsed().as_secs_f64()
    }
}

/// How much of a render the BVH walks are: the rays of `settings` (each
/// pixel's jittered camera rays as one beam, then the shadow rays from
/// their hits to each light as one beam a light), gathered once in world
/// space into one array in the order the render walks them and in fours
/// as the render makes them (`Rays4`, walked by `Bvh::intersect_fours`
/// and `occluded_fours`: a beam's rays read from memory the hardware has
/// prefetched, not from scattered allocations, whose reads were a third of
/// the time once), then only walked, one thread, interleaved with
/// one-thread renders.
fn walks_alone(scene: &lucent_scene::Scene, prepared: &Prepared, settings: &RenderSettings, one: &rayon::ThreadPool) {
    let bvh = Bvh::build(&benchmark::world_triangles(scene));
    let bvh4 = bvh.clone().with_lanes(LaneWidth::Four);
    let (w, h, spp) = (settings.width, settings.height, settings.samples_per_pixel);
    let camera = CameraRays::new(&scene.camera, w, h, None).expect("the benchmark's camera");
    let (point, sun) = (Vec3::new(2.0, 4.0, 3.0), Vec3::new(-1.0, 2.0, 1.0).normalize());
    let mut all = Rays::default();
    let mut hits = vec![None; spp as usize];
    for (x, y) in (0..h).flat_map(|y| (0..w).map(move |x| (x, y))) {
        let mut rng = lucent_reference::sampling::Rng::for_pixel(settings.seed, x, y);
        let eye: Vec<(Ray, f32)> = (0..spp)
            .map(|_| {
                let j = rng.next_2d();
                let (o, d) = camera.world_ray(f64::from(x) + j.x, f64::from(y) + j.y, DVec2::ZERO);
                (Ray::new(o.as_vec3(), d.as_vec3()), f32::MAX)
            })
            .collect();
        let rays: Vec<Ray> = eye.iter().map(|(r, _)| *r).collect();
        let (t_min, t_max) = (vec![0.0; rays.len()], vec![f32::MAX; rays.len()]);
        bvh.intersect_coherent(&rays, &t_min, &t_max, &mut hits[..rays.len()]);
        all.push(true, &eye);
        let (mut to_point, mut to_sun) = (Vec::new(), Vec::new());
        for (ray, hit) in rays.iter().zip(&hits).filter_map(|(r, h)| h.map(|h| (r, h))) {
            let [a, b, c] = bvh.triangles()[hit.prim as usize];
            let n = (b - a).cross(c - a).normalize();
            let n = if n.dot(ray.dir()) > 0.0 { -n } else { n };
            let o = ray.origin() + ray.dir() * hit.t as f32 + n * 1e-4;
            let v = point - o;
            if v.dot(n) > 0.0 {
                to_point.push((Ray::new(o, v.normalize()), v.length()));
            }
            if sun.dot(n) > 0.0 {
                to_sun.push((Ray::new(o, sun), f32::INFINITY));
            }
        }
        all.push(false, &to_point);
        all.push(false, &to_sun);
    }
    let rays = all.t_min.len();
    let (mut walks, mut walks4, mut renders, mut shares) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let longest = all.beams.iter().map(|b| b.1.len()).max().unwrap_or(0);
    let (mut hits, mut blocked) = (vec![None; longest], vec![false; longest]);
    for _ in 0..ROUNDS {
        let walk = all.walk(&bvh, &mut hits, &mut blocked);
        let walk4 = all.walk(&bvh4, &mut hits, &mut blocked);
        let t = Instant::now();
        let image = one.install(|| prepared.render(settings, &Uniform(DVec3::ZERO)).expect("valid settings"));
        let render = t.elapsed().as_secs_f64();
        walks.push(rays as f64 / walk / 1e6);
        walks4.push(rays as f64 / walk4 / 1e6);
        renders.push((image.stats.primary + image.stats.shadow) as f64 / render / 1e6);
        shares.push(walk / render);
    }
    let ((lo, hi), (lo4, hi4)) = (range(&walks), range(&walks4));
    println!(
        "walks alone, 1 thread (the render's {rays} rays gathered first, no set-up or shading): median {:.2} M rays/s \
         (range {lo:.2} to {hi:.2}) at {:?} lanes, {:.2} (range {lo4:.2} to {hi4:.2}) at four; \
         the render in the same rounds {:.2}: the walks are {:.0}% of its time",
        median(&mut walks),
        bvh.lanes(),
        median(&mut walks4),
        median(&mut renders),
        100.0 * median(&mut shares)
    );
}

/// The BVH build at 10^4, 10^5 and 10^6 triangles.
fn build_times() {
    let mut first: Option<f64> = None;
    let (two_threads, one_thread) = (pool(2), pool(1));
    for n in [10_000usize, 100_000, 1_000_000] {
        let soup = benchmark::world_triangles(&benchmark::scene(n));
        // Best of three on 2 threads and on 1, interleaved.
        let (mut two, mut one) = (f64::INFINITY, f64::INFINITY);
        let mut bvh = None;
        for _ in 0..3 {
            let t = Instant::now();
            bvh = Some(two_threads.install(|| Bvh::build(&soup)));
            two = two.min(t.elapsed().as_secs_f64());
            let t = Instant::now();
            std::hint::black_box(one_thread.install(|| Bvh::build(&soup)));
            one = one.min(t.elapsed().as_secs_f64());
        }
        let m = soup.len() as f64;
        let per = two / (m * m.log2());
        let growth = per / *first.get_or_insert(per);
        let stats = bvh.expect("three builds").stats();
        println!(
            "bvh build, {} triangles: {:.1} ms on 2 threads, {:.1} ms on 1 ({} nodes, depth {}, SAH cost {:.1}); \
             time / (n log2 n) is {growth:.2}x that of 10^4",
            soup.len(),
            two * 1e3,
            one * 1e3,
            stats.nodes,
            stats.depth,
            stats.sah_cost
        );
    }
}

/// Mitsuba 3 on the same triangles, interleaved with lucent's renders.
fn mitsuba(scene: &lucent_scene::Scene, prepared: &Prepared) {
    let python = std::env::var("LUCENT_PYTHON").unwrap_or_else(|_| "python3".into());
    let found = Command::new(&python).args(["-c", "import mitsuba"]).output();
    if !found.is_ok_and(|o| o.status.success()) {
        println!("mitsuba: skipped, `{python} -c \"import mitsuba\"` fails (pip install mitsuba to compare)");
        return;
    }
    let dir = std::env::temp_dir().join(format!("lucent-rays-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    let obj = dir.join("benchmark.obj");
    std::fs::write(&obj, obj_text(&benchmark::world_triangles(scene))).expect("write the OBJ");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/mitsuba_peer.py");
    let (width, height, spp) = (256u32, 256u32, 32u32);
    let settings = RenderSettings { samples_per_pixel: spp, ..RenderSettings::new(width, height) };
    let env = Uniform(DVec3::ZERO);
    for variant in ["scalar_rgb", "llvm_ad_rgb"] {
        let (mut ours, mut theirs) = (Vec::new(), Vec::new());
        let (mut failure, mut rays) = (None, 0);
        for _ in 0..ROUNDS {
            let t = Instant::now();
            let image = prepared.render(&settings, &env).expect("valid settings");
            ours.push(t.elapsed().as_secs_f64());
            rays = image.stats.primary + image.stats.shadow;
            let mut command = Command::new(&python);
            if let Some(llvm) = newest_libllvm() {
                command.env("DRJIT_LIBLLVM_PATH", llvm);
            }
            let out = command
                .arg(&script)
                .arg(&obj)
                .args([width, height, spp].map(|v| v.to_string()))
                .args([variant, "1"])
                .output()
                .expect("run python");
            let text = String::from_utf8_lossy(&out.stdout);
            match text.lines().find_map(|l| l.strip_prefix("seconds ")).and_then(|s| s.trim().parse::<f64>().ok()) {
                Some(s) if out.status.success() => theirs.push(s),
                _ => {
                    let err = String::from_utf8_lossy(&out.stderr);
                    failure = Some(err.lines().rev().find(|l| !l.trim().is_empty()).unwrap_or("no output").to_string());
                    break;
                }
            }
        }
        if let Some(why) = failure {
            println!("mitsuba {variant}: skipped, it failed: {why}");
            continue;
        }
        let ratios: Vec<f64> = ours.iter().zip(&theirs).map(|(a, b)| a / b).collect();
        let (lo, hi) = range(&ratios);
        let (a, b) = (median(&mut ours), median(&mut theirs));
        println!(
            "mitsuba {variant}: 256x256 x 32 spp in {b:.3} s (median of {ROUNDS}), lucent {a:.3} s in the same rounds: \
             lucent takes {:.2}x Mitsuba's time (round by round {lo:.2} to {hi:.2}); at lucent's {rays} rays that is \
             {:.2} M rays/s for Mitsuba, {:.2} for lucent",
            a / b,
            rays as f64 / b / 1e6,
            rays as f64 / a / 1e6
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The libLLVM with the highest major version in the system's library
/// folder, unless `DRJIT_LIBLLVM_PATH` already names one (Dr.Jit would
/// otherwise take the first it finds, which may be too old).
fn newest_libllvm() -> Option<std::path::PathBuf> {
    if std::env::var_os("DRJIT_LIBLLVM_PATH").is_some() {
        return None;
    }
    let dir = Path::new("/usr/lib/x86_64-linux-gnu");
    let major = |name: &str| -> Option<u32> {
        let rest = name.strip_prefix("libLLVM")?.trim_start_matches(['-', '.']);
        let rest = rest.strip_prefix("so.").unwrap_or(rest);
        rest.split(|c: char| !c.is_ascii_digit()).next()?.parse().ok()
    };
    std::fs::read_dir(dir)
        .ok()?
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let name = e.file_name().into_string().ok()?;
            Some((major(&name)?, e.path()))
        })
        .max_by_key(|(m, _)| *m)
        .map(|(_, p)| p)
}

/// `triangles` as an OBJ file: three vertices per triangle, no sharing.
fn obj_text(triangles: &[lucent_reference::bvh::Triangle]) -> String {
    let mut s = String::with_capacity(triangles.len() * 100);
    for t in triangles {
        for v in t {
            let _ = writeln!(s, "v {} {} {}", v.x, v.y, v.z);
        }
    }
    for k in 0..triangles.len() {
        let _ = writeln!(s, "f {} {} {}", 3 * k + 1, 3 * k + 2, 3 * k + 3);
    }
    s
}
