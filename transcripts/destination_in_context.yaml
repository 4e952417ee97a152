version: 1
description: >
  Destination clarification with the same machinery: two red blocks to put the duck on; "cancel"
  ends the destination question with nothing moved; asked again, "the one in front" (the
  user's front) settles it.
scene: {file: scenes/ducks_front.json}
grounder: auto
policy: pomdp
turns:
  - user: put the white duck on the red block
    expect: {asks: true}
  - user: cancel
    expect: {says: "never mind", refuses: false}
  - user: put the white duck on the red block
    expect: {asks: true}
  - user: the one in front
    expect: {places: {object: 4, onto: 6}}
