# A ground plane and nothing else (the CAT Vehicle's empty world).
name: empty
ground: {size: 2000, friction: 1.0}
