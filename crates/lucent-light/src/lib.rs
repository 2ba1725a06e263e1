//! Lighting models as f64 CPU references with their WGSL twins: diffuse and shiny, coloured point and directional lights, ambient
