# modules/mesh: placeholder until the mesh module lands.
