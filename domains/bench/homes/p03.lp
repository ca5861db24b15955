% s3o bench generate: family homes, seed 0, sizes 3,5,8,12,16,20,30,40,60, per-size 2
% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: home-o05-1  sha256: a88ecba63608707c8eb20cdf70bf7edef40b491f2012b54cf2841e32163f73d1
% partition rank: 1  locations: 5  goal objects: 5
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_item_1,l_l1).
at(o_item_2,l_l2).
at(o_item_3,l_l3).
at(o_item_4,l_l4).
at(o_item_5,l_l4).
bound(1355).
end_regret(l_l1,0).
end_regret(l_l2,0).
end_regret(l_l3,73).
end_regret(l_l4,59).
end_regret(l_start,20).
leg(l_l1,l_l2,542).
leg(l_l1,l_l3,435).
leg(l_l1,l_l4,367).
leg(l_l2,l_l1,542).
leg(l_l2,l_l3,452).
leg(l_l2,l_l4,466).
leg(l_l3,l_l1,435).
leg(l_l3,l_l2,452).
leg(l_l3,l_l4,294).
leg(l_l4,l_l1,367).
leg(l_l4,l_l2,466).
leg(l_l4,l_l3,294).
leg(l_start,l_l1,242).
leg(l_start,l_l2,523).
leg(l_start,l_l3,416).
leg(l_start,l_l4,347).
regret(l_l1,l_l2,17).
regret(l_l1,l_l3,82).
regret(l_l1,l_l4,0).
regret(l_l2,l_l1,280).
regret(l_l2,l_l3,99).
regret(l_l2,l_l4,99).
regret(l_l3,l_l1,246).
regret(l_l3,l_l2,0).
regret(l_l3,l_l4,0).
regret(l_l4,l_l1,164).
regret(l_l4,l_l2,0).
regret(l_l4,l_l3,0).
regret(l_start,l_l1,0).
regret(l_start,l_l2,18).
regret(l_start,l_l3,83).
regret(l_start,l_l4,0).
