; s3o bench generate: family synthetic, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: synthetic-n09-2  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 9  goal objects: 12
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=910, speed=0.4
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
    (at o_obj09 l_loc02)
    (at o_obj10 l_loc06)
    (at o_obj11 l_loc05)
    (at o_obj12 l_loc01)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 378)
    (= (travel l_loc01 l_loc03) 374)
    (= (travel l_loc01 l_loc04) 431)
    (= (travel l_loc01 l_loc05) 320)
    (= (travel l_loc01 l_loc06) 333)
    (= (travel l_loc01 l_loc07) 457)
    (= (travel l_loc01 l_loc08) 465)
    (= (travel l_loc01 l_start) 350)
    (= (travel l_loc02 l_loc01) 378)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 305)
    (= (travel l_loc02 l_loc04) 277)
    (= (travel l_loc02 l_loc05) 269)
    (= (travel l_loc02 l_loc06) 282)
    (= (travel l_loc02 l_loc07) 279)
    (= (travel l_loc02 l_loc08) 302)
    (= (travel l_loc02 l_start) 262)
    (= (travel l_loc03 l_loc01) 374)
    (= (travel l_loc03 l_loc02) 305)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 381)
    (= (travel l_loc03 l_loc05) 273)
    (= (travel l_loc03 l_loc06) 359)
    (= (travel l_loc03 l_loc07) 349)
    (= (travel l_loc03 l_loc08) 399)
    (= (travel l_loc03 l_start) 249)
    (= (travel l_loc04 l_loc01) 431)
    (= (travel l_loc04 l_loc02) 277)
    (= (travel l_loc04 l_loc03) 381)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_loc05) 342)
    (= (travel l_loc04 l_loc06) 303)
    (= (travel l_loc04 l_loc07) 274)
    (= (travel l_loc04 l_loc08) 234)
    (= (travel l_loc04 l_start) 339)
    (= (travel l_loc05 l_loc01) 320)
    (= (travel l_loc05 l_loc02) 269)
    (= (travel l_loc05 l_loc03) 273)
    (= (travel l_loc05 l_loc04) 342)
    (= (travel l_loc05 l_loc05) 0)
    (= (travel l_loc05 l_loc06) 289)
    (= (travel l_loc05 l_loc07) 344)
    (= (travel l_loc05 l_loc08) 370)
    (= (travel l_loc05 l_start) 231)
    (= (travel l_loc06 l_loc01) 333)
    (= (travel l_loc06 l_loc02) 282)
    (= (travel l_loc06 l_loc03) 359)
    (= (travel l_loc06 l_loc04) 303)
    (= (travel l_loc06 l_loc05) 289)
    (= (travel l_loc06 l_loc06) 0)
    (= (travel l_loc06 l_loc07) 350)
    (= (travel l_loc06 l_loc08) 337)
    (= (travel l_loc06 l_start) 310)
    (= (travel l_loc07 l_loc01) 457)
    (= (travel l_loc07 l_loc02) 279)
    (= (travel l_loc07 l_loc03) 349)
    (= (travel l_loc07 l_loc04) 274)
    (= (travel l_loc07 l_loc05) 344)
    (= (travel l_loc07 l_loc06) 350)
    (= (travel l_loc07 l_loc07) 0)
    (= (travel l_loc07 l_loc08) 266)
    (= (travel l_loc07 l_start) 325)
    (= (travel l_loc08 l_loc01) 465)
    (= (travel l_loc08 l_loc02) 302)
    (= (travel l_loc08 l_loc03) 399)
    (= (travel l_loc08 l_loc04) 234)
    (= (travel l_loc08 l_loc05) 370)
    (= (travel l_loc08 l_loc06) 337)
    (= (travel l_loc08 l_loc07) 266)
    (= (travel l_loc08 l_loc08) 0)
    (= (travel l_loc08 l_start) 362)
    (= (travel l_start l_loc01) 350)
    (= (travel l_start l_loc02) 262)
    (= (travel l_start l_loc03) 249)
    (= (travel l_start l_loc04) 339)
    (= (travel l_start l_loc05) 231)
    (= (travel l_start l_loc06) 310)
    (= (travel l_start l_loc07) 325)
    (= (travel l_start l_loc08) 362)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj01) (inhand o_obj02) (inhand o_obj03) (inhand o_obj04) (inhand o_obj05) (inhand o_obj06) (inhand o_obj07) (inhand o_obj08) (inhand o_obj09) (inhand o_obj10) (inhand o_obj11) (inhand o_obj12)))
  (:metric minimize (total-cost)))
