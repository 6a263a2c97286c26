// How unlike two view depths are, for depth-aware upsampling: the relative difference,
// with sky (depth 0) infinitely far: alike with sky, unlike anything else.
// Needs: nothing.
// Options: none.
float depthGap(float there, float here) {
    if (here <= 0.0 || there <= 0.0) {
        return here == there ? 0.0 : 1e30;
    }
    return abs(there - here) / here;
}
