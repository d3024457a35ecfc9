// Mesh level n = 12 of pullout_3d_body.geo (cells per 45-degree arc).
n = 12;
Include "pullout_3d_body.geo";
