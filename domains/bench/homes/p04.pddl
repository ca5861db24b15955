; s3o bench generate: family homes, seed 0, sizes 3,5,8,12,16,20,30,40,60, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: home-o05-2  sha256: cb1a25927337e4fc34cb44aa3cb3d270a132de637cc9ea02bb54994e82b39576
; partition rank: 1  locations: 6  goal objects: 5
; costs: integer tenths of a second; pickup cost 50
; parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
(define (problem s3o_homes-k1)
  (:domain s3o_homes)
  (:objects
    l_l1 - location
    l_l2 - location
    l_l3 - location
    l_l4 - location
    l_l5 - location
    l_start - location
    o_item_1 - item
    o_item_2 - item
    o_item_3 - item
    o_item_4 - item
    o_item_5 - item
  )
  (:init
    (robot-at l_start)
    (at o_item_1 l_l1)
    (at o_item_2 l_l2)
    (at o_item_3 l_l3)
    (at o_item_4 l_l4)
    (at o_item_5 l_l5)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 298)
    (= (travel l_l1 l_l3) 328)
    (= (travel l_l1 l_l4) 306)
    (= (travel l_l1 l_l5) 345)
    (= (travel l_l1 l_start) 296)
    (= (travel l_l2 l_l1) 298)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 284)
    (= (travel l_l2 l_l4) 405)
    (= (travel l_l2 l_l5) 443)
    (= (travel l_l2 l_start) 394)
    (= (travel l_l3 l_l1) 328)
    (= (travel l_l3 l_l2) 284)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 434)
    (= (travel l_l3 l_l5) 473)
    (= (travel l_l3 l_start) 424)
    (= (travel l_l4 l_l1) 306)
    (= (travel l_l4 l_l2) 405)
    (= (travel l_l4 l_l3) 434)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_l5) 265)
    (= (travel l_l4 l_start) 211)
    (= (travel l_l5 l_l1) 345)
    (= (travel l_l5 l_l2) 443)
    (= (travel l_l5 l_l3) 473)
    (= (travel l_l5 l_l4) 265)
    (= (travel l_l5 l_l5) 200)
    (= (travel l_l5 l_start) 265)
    (= (travel l_start l_l1) 296)
    (= (travel l_start l_l2) 394)
    (= (travel l_start l_l3) 424)
    (= (travel l_start l_l4) 211)
    (= (travel l_start l_l5) 265)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_item_1) (inhand o_item_2) (inhand o_item_3) (inhand o_item_4) (inhand o_item_5)))
  (:metric minimize (total-cost)))
