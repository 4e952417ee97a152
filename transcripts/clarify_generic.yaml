version: 1
description: >
  The generic baseline points at candidates in order of belief and asks "this one?";
  it reads yes and no only.
scene: {file: scenes/mugs.json}
grounder: adcg
policy: generic
turns:
  - user: pick up the mug
    expect: {asks: true, says: "this one"}
  - user: "no"
    expect: {asks: true, says: "this one"}
  - user: "yes"
    expect: {picks: 2}
