; s3o bench generate: family synthetic, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: synthetic-n07-2  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 7  goal objects: 9
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=708, speed=0.4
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
    (at o_obj08 l_loc05)
    (at o_obj09 l_loc02)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 368)
    (= (travel l_loc01 l_loc03) 254)
    (= (travel l_loc01 l_loc04) 430)
    (= (travel l_loc01 l_loc05) 384)
    (= (travel l_loc01 l_loc06) 234)
    (= (travel l_loc01 l_start) 449)
    (= (travel l_loc02 l_loc01) 368)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 317)
    (= (travel l_loc02 l_loc04) 328)
    (= (travel l_loc02 l_loc05) 444)
    (= (travel l_loc02 l_loc06) 340)
    (= (travel l_loc02 l_start) 404)
    (= (travel l_loc03 l_loc01) 254)
    (= (travel l_loc03 l_loc02) 317)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 398)
    (= (travel l_loc03 l_loc05) 403)
    (= (travel l_loc03 l_loc06) 224)
    (= (travel l_loc03 l_start) 436)
    (= (travel l_loc04 l_loc01) 430)
    (= (travel l_loc04 l_loc02) 328)
    (= (travel l_loc04 l_loc03) 398)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_loc05) 395)
    (= (travel l_loc04 l_loc06) 417)
    (= (travel l_loc04 l_start) 292)
    (= (travel l_loc05 l_loc01) 384)
    (= (travel l_loc05 l_loc02) 444)
    (= (travel l_loc05 l_loc03) 403)
    (= (travel l_loc05 l_loc04) 395)
    (= (travel l_loc05 l_loc05) 0)
    (= (travel l_loc05 l_loc06) 402)
    (= (travel l_loc05 l_start) 338)
    (= (travel l_loc06 l_loc01) 234)
    (= (travel l_loc06 l_loc02) 340)
    (= (travel l_loc06 l_loc03) 224)
    (= (travel l_loc06 l_loc04) 417)
    (= (travel l_loc06 l_loc05) 402)
    (= (travel l_loc06 l_loc06) 0)
    (= (travel l_loc06 l_start) 448)
    (= (travel l_start l_loc01) 449)
    (= (travel l_start l_loc02) 404)
    (= (travel l_start l_loc03) 436)
    (= (travel l_start l_loc04) 292)
    (= (travel l_start l_loc05) 338)
    (= (travel l_start l_loc06) 448)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj01) (inhand o_obj02) (inhand o_obj03) (inhand o_obj04) (inhand o_obj05) (inhand o_obj06) (inhand o_obj07) (inhand o_obj08) (inhand o_obj09)))
  (:metric minimize (total-cost)))
