// Mesh level n = 4 of pullout_3d_body.geo (cells per 45-degree arc).
n = 4;
Include "pullout_3d_body.geo";
