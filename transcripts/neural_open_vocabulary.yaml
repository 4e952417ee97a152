version: 1
description: >
  Words outside ADCG's lexicon ("rubber duck") route to the neural grounder; "teddy bear",
  which both know, goes to whichever is more confident.
scene: {file: scenes/kitchen.json}
grounder: auto
policy: pomdp
turns:
  - user: give me the teddy bear
    expect: {picks: 4}
  - user: put it down
    expect: {places: {object: 4, near: [0.62, -0.13]}}
  - user: pick up the rubber duck
    expect: {picks: 3, grounder: neural}
  - user: put it next to the blue cup
    expect: {places: {object: 3, near: [0.45, -0.08]}}
