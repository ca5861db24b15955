; s3o bench generate: family synthetic, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: synthetic-n09-1  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 9  goal objects: 12
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=909, speed=0.4
(define (problem s3o_synthetic-k1)
  (:domain s3o_synthetic)
  (:objects
    l_loc01 - location
    l_loc02 - location
    l_loc03 - location
    l_loc04 - location
    l_loc05 - location
    l_loc06 - location
    l_loc07 - location
    l_loc08 - location
    l_start - location
    o_obj01 - item
    o_obj02 - item
    o_obj03 - item
    o_obj04 - item
    o_obj05 - item
    o_obj06 - item
    o_obj07 - item
    o_obj08 - item
    o_obj09 - item
    o_obj10 - item
    o_obj11 - item
    o_obj12 - item
  )
  (:init
    (robot-at l_start)
    (at o_obj01 l_loc01)
    (at o_obj02 l_loc02)
    (at o_obj03 l_loc03)
    (at o_obj04 l_loc04)
    (at o_obj05 l_loc05)
    (at o_obj06 l_loc06)
    (at o_obj07 l_loc07)
    (at o_obj08 l_loc08)
    (at o_obj09 l_loc07)
    (at o_obj10 l_loc07)
    (at o_obj11 l_loc04)
    (at o_obj12 l_loc04)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 289)
    (= (travel l_loc01 l_loc03) 267)
    (= (travel l_loc01 l_loc04) 331)
    (= (travel l_loc01 l_loc05) 348)
    (= (travel l_loc01 l_loc06) 341)
    (= (travel l_loc01 l_loc07) 286)
    (= (travel l_loc01 l_loc08) 301)
    (= (travel l_loc01 l_start) 300)
    (= (travel l_loc02 l_loc01) 289)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 338)
    (= (travel l_loc02 l_loc04) 420)
    (= (travel l_loc02 l_loc05) 381)
    (= (travel l_loc02 l_loc06) 386)
    (= (travel l_loc02 l_loc07) 313)
    (= (travel l_loc02 l_loc08) 308)
    (= (travel l_loc02 l_start) 389)
    (= (travel l_loc03 l_loc01) 267)
    (= (travel l_loc03 l_loc02) 338)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 305)
    (= (travel l_loc03 l_loc05) 405)
    (= (travel l_loc03 l_loc06) 279)
    (= (travel l_loc03 l_loc07) 258)
    (= (travel l_loc03 l_loc08) 367)
    (= (travel l_loc03 l_start) 292)
    (= (travel l_loc04 l_loc01) 331)
    (= (travel l_loc04 l_loc02) 420)
    (= (travel l_loc04 l_loc03) 305)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_loc05) 395)
    (= (travel l_loc04 l_loc06) 356)
    (= (travel l_loc04 l_loc07) 362)
    (= (travel l_loc04 l_loc08) 396)
    (= (travel l_loc04 l_start) 237)
    (= (travel l_loc05 l_loc01) 348)
    (= (travel l_loc05 l_loc02) 381)
    (= (travel l_loc05 l_loc03) 405)
    (= (travel l_loc05 l_loc04) 395)
    (= (travel l_loc05 l_loc05) 0)
    (= (travel l_loc05 l_loc06) 484)
    (= (travel l_loc05 l_loc07) 434)
    (= (travel l_loc05 l_loc08) 274)
    (= (travel l_loc05 l_start) 361)
    (= (travel l_loc06 l_loc01) 341)
    (= (travel l_loc06 l_loc02) 386)
    (= (travel l_loc06 l_loc03) 279)
    (= (travel l_loc06 l_loc04) 356)
    (= (travel l_loc06 l_loc05) 484)
    (= (travel l_loc06 l_loc06) 0)
    (= (travel l_loc06 l_loc07) 273)
    (= (travel l_loc06 l_loc08) 441)
    (= (travel l_loc06 l_start) 358)
    (= (travel l_loc07 l_loc01) 286)
    (= (travel l_loc07 l_loc02) 313)
    (= (travel l_loc07 l_loc03) 258)
    (= (travel l_loc07 l_loc04) 362)
    (= (travel l_loc07 l_loc05) 434)
    (= (travel l_loc07 l_loc06) 273)
    (= (travel l_loc07 l_loc07) 0)
    (= (travel l_loc07 l_loc08) 380)
    (= (travel l_loc07 l_start) 348)
    (= (travel l_loc08 l_loc01) 301)
    (= (travel l_loc08 l_loc02) 308)
    (= (travel l_loc08 l_loc03) 367)
    (= (travel l_loc08 l_loc04) 396)
    (= (travel l_loc08 l_loc05) 274)
    (= (travel l_loc08 l_loc06) 441)
    (= (travel l_loc08 l_loc07) 380)
    (= (travel l_loc08 l_loc08) 0)
    (= (travel l_loc08 l_start) 359)
    (= (travel l_start l_loc01) 300)
    (= (travel l_start l_loc02) 389)
    (= (travel l_start l_loc03) 292)
    (= (travel l_start l_loc04) 237)
    (= (travel l_start l_loc05) 361)
    (= (travel l_start l_loc06) 358)
    (= (travel l_start l_loc07) 348)
    (= (travel l_start l_loc08) 359)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj01) (inhand o_obj02) (inhand o_obj03) (inhand o_obj04) (inhand o_obj05) (inhand o_obj06) (inhand o_obj07) (inhand o_obj08) (inhand o_obj09) (inhand o_obj10) (inhand o_obj11) (inhand o_obj12)))
  (:metric minimize (total-cost)))
