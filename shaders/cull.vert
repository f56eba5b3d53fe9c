// Pass 1 (cull): one point per tetrahedron; gl_VertexID = voxelIndex * uTetCount + h.
out uint vTet;
void main() { vTet = uint(gl_VertexID); }
