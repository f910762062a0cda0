# A flat circular road (Sugiyama's and Stern's ring experiments). The road is
# drawn, not modelled: cars drive on the ground plane. The physics plugin's
# `circumference` parameter overrides the length.
name: ring
ground: {size: 3000, friction: 1.0}
ring: {circumference: 260, width: 6}
