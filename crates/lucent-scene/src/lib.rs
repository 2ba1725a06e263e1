//! Meshes (procedural, OBJ, glTF) with normals, UVs and tangents, cameras, lights and the scene description
