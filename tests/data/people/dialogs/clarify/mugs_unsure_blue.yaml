version: 1
description: "unsure answer, then a follow-up place"
scene: {file: ../scenes/mugs_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the mug"
    expect: {"asks": true}
  - user: "um the blue one i think?"
    expect: {"picks": 3}
  - user: "ok put it in the bowl"
    expect: {"places": {"object": 3, "onto": 6}}
