; s3o bench generate: family homes, seed 0, sizes 3,5,8,12,16,20,30,40,60, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: home-o03-1  sha256: aabdb138956766358f263129851ccc25bbd1e6bf0dbca08b12cc72e0cae67363
; partition rank: 1  locations: 4  goal objects: 3
; costs: integer tenths of a second; pickup cost 50
; parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
(define (problem s3o_homes-k1)
  (:domain s3o_homes)
  (:objects
    l_l1 - location
    l_l2 - location
    l_l3 - location
    l_start - location
    o_item_1 - item
    o_item_2 - item
    o_item_3 - item
  )
  (:init
    (robot-at l_start)
    (at o_item_1 l_l1)
    (at o_item_2 l_l2)
    (at o_item_3 l_l3)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 326)
    (= (travel l_l1 l_l3) 214)
    (= (travel l_l1 l_start) 237)
    (= (travel l_l2 l_l1) 326)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 328)
    (= (travel l_l2 l_start) 338)
    (= (travel l_l3 l_l1) 214)
    (= (travel l_l3 l_l2) 328)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_start) 231)
    (= (travel l_start l_l1) 237)
    (= (travel l_start l_l2) 338)
    (= (travel l_start l_l3) 231)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_item_1) (inhand o_item_2) (inhand o_item_3)))
  (:metric minimize (total-cost)))
