// Mesh level n = 6 of pullout_3d_body.geo (cells per 45-degree arc).
n = 6;
Include "pullout_3d_body.geo";
