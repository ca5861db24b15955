; s3o bench generate: family synthetic, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: synthetic-n07-1  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 7  goal objects: 9
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=707, speed=0.4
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
    (at o_obj07 l_loc06)
    (at o_obj08 l_loc06)
    (at o_obj09 l_loc01)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 324)
    (= (travel l_loc01 l_loc03) 278)
    (= (travel l_loc01 l_loc04) 306)
    (= (travel l_loc01 l_loc05) 397)
    (= (travel l_loc01 l_loc06) 369)
    (= (travel l_loc01 l_start) 344)
    (= (travel l_loc02 l_loc01) 324)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 349)
    (= (travel l_loc02 l_loc04) 219)
    (= (travel l_loc02 l_loc05) 273)
    (= (travel l_loc02 l_loc06) 245)
    (= (travel l_loc02 l_start) 281)
    (= (travel l_loc03 l_loc01) 278)
    (= (travel l_loc03 l_loc02) 349)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 336)
    (= (travel l_loc03 l_loc05) 412)
    (= (travel l_loc03 l_loc06) 391)
    (= (travel l_loc03 l_start) 322)
    (= (travel l_loc04 l_loc01) 306)
    (= (travel l_loc04 l_loc02) 219)
    (= (travel l_loc04 l_loc03) 336)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_loc05) 292)
    (= (travel l_loc04 l_loc06) 263)
    (= (travel l_loc04 l_start) 285)
    (= (travel l_loc05 l_loc01) 397)
    (= (travel l_loc05 l_loc02) 273)
    (= (travel l_loc05 l_loc03) 412)
    (= (travel l_loc05 l_loc04) 292)
    (= (travel l_loc05 l_loc05) 0)
    (= (travel l_loc05 l_loc06) 231)
    (= (travel l_loc05 l_start) 307)
    (= (travel l_loc06 l_loc01) 369)
    (= (travel l_loc06 l_loc02) 245)
    (= (travel l_loc06 l_loc03) 391)
    (= (travel l_loc06 l_loc04) 263)
    (= (travel l_loc06 l_loc05) 231)
    (= (travel l_loc06 l_loc06) 0)
    (= (travel l_loc06 l_start) 299)
    (= (travel l_start l_loc01) 344)
    (= (travel l_start l_loc02) 281)
    (= (travel l_start l_loc03) 322)
    (= (travel l_start l_loc04) 285)
    (= (travel l_start l_loc05) 307)
    (= (travel l_start l_loc06) 299)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj01) (inhand o_obj02) (inhand o_obj03) (inhand o_obj04) (inhand o_obj05) (inhand o_obj06) (inhand o_obj07) (inhand o_obj08) (inhand o_obj09)))
  (:metric minimize (total-cost)))
