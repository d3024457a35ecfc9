// Mesh level n = 8 of pullout_3d_body.geo (cells per 45-degree arc).
n = 8;
Include "pullout_3d_body.geo";
