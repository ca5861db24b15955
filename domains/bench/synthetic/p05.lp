% s3o bench generate: family synthetic, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: synthetic-n05-2  sha256: 0000000000000000000000000000000000000000000000000000000000000000
% partition rank: 1  locations: 5  goal objects: 6
% costs: integer tenths of a second; pickup cost 50
% parameters: delta=5.0, gamma=20.0, seed=506, speed=0.4
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_obj01,l_loc01).
at(o_obj02,l_loc02).
at(o_obj03,l_loc03).
at(o_obj04,l_loc04).
at(o_obj05,l_loc02).
at(o_obj06,l_loc03).
bound(1011).
end_regret(l_loc01,0).
end_regret(l_loc02,2).
end_regret(l_loc03,0).
end_regret(l_loc04,8).
end_regret(l_start,2).
leg(l_loc01,l_loc02,255).
leg(l_loc01,l_loc03,336).
leg(l_loc01,l_loc04,240).
leg(l_loc02,l_loc01,255).
leg(l_loc02,l_loc03,334).
leg(l_loc02,l_loc04,216).
leg(l_loc03,l_loc01,336).
leg(l_loc03,l_loc02,334).
leg(l_loc03,l_loc04,328).
leg(l_loc04,l_loc01,240).
leg(l_loc04,l_loc02,216).
leg(l_loc04,l_loc03,328).
leg(l_start,l_loc01,243).
leg(l_start,l_loc02,271).
leg(l_start,l_loc03,378).
leg(l_start,l_loc04,263).
regret(l_loc01,l_loc02,31).
regret(l_loc01,l_loc03,0).
regret(l_loc01,l_loc04,22).
regret(l_loc02,l_loc01,12).
regret(l_loc02,l_loc03,0).
regret(l_loc02,l_loc04,0).
regret(l_loc03,l_loc01,91).
regret(l_loc03,l_loc02,110).
regret(l_loc03,l_loc04,110).
regret(l_loc04,l_loc01,3).
regret(l_loc04,l_loc02,0).
regret(l_loc04,l_loc03,0).
regret(l_start,l_loc01,0).
regret(l_start,l_loc02,49).
regret(l_start,l_loc03,44).
regret(l_start,l_loc04,47).
