version: 1
description: >
  A corrective answer ("no, the green one") counts as evidence (INGRESS equation 3) and
  settles the question in one turn.
scene: {file: scenes/mugs.json}
grounder: adcg
policy: pomdp
turns:
  - user: pick up the cup
    expect: {asks: true, says: "red mug"}
  - user: no, the green one
    expect: {picks: 3}
  - user: put it on the red block
    expect: {places: {object: 3, onto: 5}}
