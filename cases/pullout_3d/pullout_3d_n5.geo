// Mesh level n = 5 of pullout_3d_body.geo (cells per 45-degree arc).
n = 5;
Include "pullout_3d_body.geo";
