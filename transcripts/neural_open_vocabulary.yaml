version: 1
description: >
  Words outside ADCG's lexicon ("stuffed animal", "rubber") route to the neural
  grounder; when it is unsure (a bare "rubber duck") the other grounder's calibrated
  confidence may overrule it, and the right object comes up either way.
scene: {file: scenes/kitchen.json}
grounder: auto
policy: pomdp
turns:
  - user: pick up the brown stuffed animal
    expect: {picks: 4, grounder: neural}
  - user: put it down
    expect: {places: {object: 4, near: [0.62, -0.13]}}
  - user: pick up the yellow rubber duck
    expect: {picks: 3, grounder: neural}
  - user: put it next to the brown stuffed animal
    expect: {grounder: neural, says: "next to the medium brown teddy (4)"}
  - user: pick up the rubber duck
    expect: {picks: 3}
