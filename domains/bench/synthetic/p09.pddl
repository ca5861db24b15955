; s3o bench generate: family synthetic, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: synthetic-n07-3  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 7  goal objects: 9
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=709, speed=0.4
(define (problem s3o_synthetic-k1)
  (:domain s3o_synthetic)
  (:objects
    l_loc01 - location
    l_loc02 - location
    l_loc03 - location
    l_loc04 - location
    l_loc05 - location
    l_loc06 - location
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
  )
  (:init
    (robot-at l_start)
    (at o_obj01 l_loc01)
    (at o_obj02 l_loc02)
    (at o_obj03 l_loc03)
    (at o_obj04 l_loc04)
    (at o_obj05 l_loc05)
    (at o_obj06 l_loc06)
    (at o_obj07 l_loc05)
    (at o_obj08 l_loc06)
    (at o_obj09 l_loc02)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 328)
    (= (travel l_loc01 l_loc03) 326)
    (= (travel l_loc01 l_loc04) 272)
    (= (travel l_loc01 l_loc05) 395)
    (= (travel l_loc01 l_loc06) 326)
    (= (travel l_loc01 l_start) 330)
    (= (travel l_loc02 l_loc01) 328)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 398)
    (= (travel l_loc02 l_loc04) 383)
    (= (travel l_loc02 l_loc05) 412)
    (= (travel l_loc02 l_loc06) 244)
    (= (travel l_loc02 l_start) 274)
    (= (travel l_loc03 l_loc01) 326)
    (= (travel l_loc03 l_loc02) 398)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 271)
    (= (travel l_loc03 l_loc05) 294)
    (= (travel l_loc03 l_loc06) 367)
    (= (travel l_loc03 l_start) 346)
    (= (travel l_loc04 l_loc01) 272)
    (= (travel l_loc04 l_loc02) 383)
    (= (travel l_loc04 l_loc03) 271)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_loc05) 360)
    (= (travel l_loc04 l_loc06) 366)
    (= (travel l_loc04 l_start) 357)
    (= (travel l_loc05 l_loc01) 395)
    (= (travel l_loc05 l_loc02) 412)
    (= (travel l_loc05 l_loc03) 294)
    (= (travel l_loc05 l_loc04) 360)
    (= (travel l_loc05 l_loc05) 0)
    (= (travel l_loc05 l_loc06) 370)
    (= (travel l_loc05 l_start) 341)
    (= (travel l_loc06 l_loc01) 326)
    (= (travel l_loc06 l_loc02) 244)
    (= (travel l_loc06 l_loc03) 367)
    (= (travel l_loc06 l_loc04) 366)
    (= (travel l_loc06 l_loc05) 370)
    (= (travel l_loc06 l_loc06) 0)
    (= (travel l_loc06 l_start) 230)
    (= (travel l_start l_loc01) 330)
    (= (travel l_start l_loc02) 274)
    (= (travel l_start l_loc03) 346)
    (= (travel l_start l_loc04) 357)
    (= (travel l_start l_loc05) 341)
    (= (travel l_start l_loc06) 230)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj01) (inhand o_obj02) (inhand o_obj03) (inhand o_obj04) (inhand o_obj05) (inhand o_obj06) (inhand o_obj07) (inhand o_obj08) (inhand o_obj09)))
  (:metric minimize (total-cost)))
