"""Times Mitsuba 3 on lucent-reference's benchmark scene, for the rays bench.

Usage: python3 mitsuba_peer.py SCENE.obj WIDTH HEIGHT SPP VARIANT ROUNDS

The scene is the OBJ the bench wrote (world-space triangles), seen by the
benchmark's camera (eye (0, 1.5, 4) looking at (0, 0.3, 0), 45 degrees
vertical), lit by the same point light (2, 4, 3), intensity 0.8, and
directional light towards (-1, 2, 1), irradiance 0.3, on a diffuse
reflectance of 0.8. The `direct` integrator with two emitter samples and no
BSDF samples traces what lucent-reference traces per sample: one camera ray
and, per hit, two shadow rays. Prints one line per round, "seconds S",
after one untimed warm-up render (which JIT-compiles the LLVM variant).
"""

import sys
import time

import mitsuba as mi


def main():
    obj, width, height, spp, variant, rounds = sys.argv[1:7]
    mi.set_variant(variant)
    scene = mi.load_dict(
        {
            "type": "scene",
            "integrator": {"type": "direct", "emitter_samples": 2, "bsdf_samples": 0},
            "sensor": {
                "type": "perspective",
                "fov": 45.0,
                "fov_axis": "y",
                "near_clip": 0.1,
                "far_clip": 100.0,
                "to_world": mi.ScalarTransform4f().look_at(origin=[0, 1.5, 4], target=[0, 0.3, 0], up=[0, 1, 0]),
                "film": {"type": "hdrfilm", "width": int(width), "height": int(height), "rfilter": {"type": "box"}},
                "sampler": {"type": "independent", "sample_count": int(spp)},
            },
            "mesh": {
                "type": "obj",
                "filename": obj,
                "face_normals": True,
                "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb", "value": [0.8, 0.8, 0.8]}},
            },
            "point": {"type": "point", "position": [2, 4, 3], "intensity": {"type": "rgb", "value": [0.8, 0.8, 0.8]}},
            "sun": {
                "type": "directional",
                "direction": [1, -2, -1],
                "irradiance": {"type": "rgb", "value": [0.3, 0.3, 0.3]},
            },
        }
    )
    image = mi.render(scene, spp=int(spp))
    mi.Bitmap(image)  # forces the evaluation of the warm-up
    for _ in range(int(rounds)):
        start = time.perf_counter()
        image = mi.render(scene, spp=int(spp))
        mi.Bitmap(image)
        print(f"seconds {time.perf_counter() - start:.6f}", flush=True)


if __name__ == "__main__":
    main()
