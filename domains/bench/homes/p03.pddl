; s3o bench generate: family homes, seed 0, sizes 3,5,8,12,16,20,30,40,60, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: home-o05-1  sha256: a88ecba63608707c8eb20cdf70bf7edef40b491f2012b54cf2841e32163f73d1
; partition rank: 1  locations: 5  goal objects: 5
; costs: integer tenths of a second; pickup cost 50
; parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
(define (problem s3o_homes-k1)
  (:domain s3o_homes)
  (:objects
    l_l1 - location
    l_l2 - location
    l_l3 - location
    l_l4 - location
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
    (at o_item_5 l_l4)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 542)
    (= (travel l_l1 l_l3) 435)
    (= (travel l_l1 l_l4) 367)
    (= (travel l_l1 l_start) 242)
    (= (travel l_l2 l_l1) 542)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 452)
    (= (travel l_l2 l_l4) 466)
    (= (travel l_l2 l_start) 523)
    (= (travel l_l3 l_l1) 435)
    (= (travel l_l3 l_l2) 452)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 294)
    (= (travel l_l3 l_start) 416)
    (= (travel l_l4 l_l1) 367)
    (= (travel l_l4 l_l2) 466)
    (= (travel l_l4 l_l3) 294)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_start) 347)
    (= (travel l_start l_l1) 242)
    (= (travel l_start l_l2) 523)
    (= (travel l_start l_l3) 416)
    (= (travel l_start l_l4) 347)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_item_1) (inhand o_item_2) (inhand o_item_3) (inhand o_item_4) (inhand o_item_5)))
  (:metric minimize (total-cost)))
