// Bunnell's occlusion between discs: the WGSL twin of lucent-ao's disc.rs,
// with the same names. The tree and the weights of its nodes are the two
// bindings every disc pass shares.

struct DiscNode {
    position: vec3<f32>,
    area: f32,
    normal: vec3<f32>,
    radius: f32,
    skip: u32,
    first: u32,
    count: u32,
    pad: u32,
}

// opening (0: every element), max_distance, weighted (0: every occluder
// counts fully), count (elements or nodes the dispatch covers).
struct DiscParams {
    opening: f32,
    max_distance: f32,
    weighted: u32,
    count: u32,
}

@group(0) @binding(0) var<storage, read> disc_nodes: array<DiscNode>;
@group(0) @binding(1) var<storage, read> disc_weights: array<f32>;

const DISC_COINCIDENT: f32 = 1e-12;
// lucent-ao's STRADDLE.
const DISC_STRADDLE: f32 = 2.0;
const DISC_PI: f32 = 3.14159265358979;
const DISC_NO_LEAF: u32 = 0xffffffffu;

fn disc_occlusion(p: vec3<f32>, n: vec3<f32>, disc: DiscNode) -> f32 {
    let v = disc.position - p;
    let d2 = dot(v, v);
    if !(d2 > DISC_COINCIDENT) {
        return 0.0;
    }
    let w = v / sqrt(d2);
    let cos_r = max(dot(n, w), 0.0);
    let projected = disc.area * (max(-dot(disc.normal, w), 0.0) + max(1.0 - length(disc.normal), 0.0) * 0.25);
    return projected * cos_r / (DISC_PI * d2 + projected);
}

fn disc_gather(p: vec3<f32>, n: vec3<f32>, exclude: u32, params: DiscParams) -> f32 {
    let max2 = params.max_distance * params.max_distance;
    let count = arrayLength(&disc_nodes);
    var sum = 0.0;
    var i = 0u;
    while i < count {
        let node = disc_nodes[i];
        let v = node.position - p;
        let d2 = dot(v, v);
        let reach = params.max_distance + node.radius;
        let leaf = node.count == 1u;
        var far = params.opening * node.radius;
        // Across the maximum distance, one disc only STRADDLE times as far
        // (disc.rs says why).
        if sqrt(d2) + node.radius > params.max_distance {
            far *= DISC_STRADDLE;
        }
        if d2 > reach * reach {
            i = node.skip;
        } else if leaf || (params.opening > 0.0 && d2 > far * far) {
            if d2 <= max2 && !(leaf && node.first == exclude) {
                var weight = 1.0;
                if params.weighted != 0u {
                    weight = disc_weights[i];
                }
                sum += weight * disc_occlusion(p, n, node);
            }
            i = node.skip;
        } else {
            i += 1u;
        }
    }
    return sum;
}

fn disc_ambient(occlusion: f32) -> f32 {
    return clamp(1.0 - occlusion, 0.0, 1.0);
}
