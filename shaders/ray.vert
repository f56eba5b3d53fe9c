// Pass 2 (ray): one point per surviving tetrahedron, its id from the cull pass's stream-out.
layout(location = 0) in uint aTet;
out uint vTet;
void main() { vTet = aTet; }
