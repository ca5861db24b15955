% s3o bench generate: family homes, seed 0, sizes 3,5,8,12,16,20,30,40,60, per-size 2
% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: home-o03-2  sha256: 4c73e1211bbe5f8329f57fb0b18bfc6f979ec3c9b161bcf119f550a5512bd7fa
% partition rank: 1  locations: 4  goal objects: 3
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_item_1,l_l1).
at(o_item_2,l_l2).
at(o_item_3,l_l3).
bound(947).
end_regret(l_l1,0).
end_regret(l_l2,0).
end_regret(l_l3,0).
end_regret(l_start,11).
leg(l_l1,l_l2,372).
leg(l_l1,l_l3,320).
leg(l_l2,l_l1,372).
leg(l_l2,l_l3,347).
leg(l_l3,l_l1,320).
leg(l_l3,l_l2,347).
leg(l_start,l_l1,280).
leg(l_start,l_l2,413).
leg(l_start,l_l3,309).
regret(l_l1,l_l2,25).
regret(l_l1,l_l3,0).
regret(l_l2,l_l1,81).
regret(l_l2,l_l3,27).
regret(l_l3,l_l1,29).
regret(l_l3,l_l2,0).
regret(l_start,l_l1,0).
regret(l_start,l_l2,77).
regret(l_start,l_l3,0).
