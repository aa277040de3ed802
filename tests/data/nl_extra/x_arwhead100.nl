g3 1 1 0	# problem unknown
 100 0 1 0 0 	# vars, constraints, objectives, ranges, eqns
 0 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 0 100 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 0 100 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
O0 0
o0
o54
99
o5
o0
o5
v0
n2
o5
v99
n2
n2
o5
o0
o5
v1
n2
o5
v99
n2
n2
o5
o0
o5
v2
n2
o5
v99
n2
n2
o5
o0
o5
v3
n2
o5
v99
n2
n2
o5
o0
o5
v4
n2
o5
v99
n2
n2
o5
o0
o5
v5
n2
o5
v99
n2
n2
o5
o0
o5
v6
n2
o5
v99
n2
n2
o5
o0
o5
v7
n2
o5
v99
n2
n2
o5
o0
o5
v8
n2
o5
v99
n2
n2
o5
o0
o5
v9
n2
o5
v99
n2
n2
o5
o0
o5
v10
n2
o5
v99
n2
n2
o5
o0
o5
v11
n2
o5
v99
n2
n2
o5
o0
o5
v12
n2
o5
v99
n2
n2
o5
o0
o5
v13
n2
o5
v99
n2
n2
o5
o0
o5
v14
n2
o5
v99
n2
n2
o5
o0
o5
v15
n2
o5
v99
n2
n2
o5
o0
o5
v16
n2
o5
v99
n2
n2
o5
o0
o5
v17
n2
o5
v99
n2
n2
o5
o0
o5
v18
n2
o5
v99
n2
n2
o5
o0
o5
v19
n2
o5
v99
n2
n2
o5
o0
o5
v20
n2
o5
v99
n2
n2
o5
o0
o5
v21
n2
o5
v99
n2
n2
o5
o0
o5
v22
n2
o5
v99
n2
n2
o5
o0
o5
v23
n2
o5
v99
n2
n2
o5
o0
o5
v24
n2
o5
v99
n2
n2
o5
o0
o5
v25
n2
o5
v99
n2
n2
o5
o0
o5
v26
n2
o5
v99
n2
n2
o5
o0
o5
v27
n2
o5
v99
n2
n2
o5
o0
o5
v28
n2
o5
v99
n2
n2
o5
o0
o5
v29
n2
o5
v99
n2
n2
o5
o0
o5
v30
n2
o5
v99
n2
n2
o5
o0
o5
v31
n2
o5
v99
n2
n2
o5
o0
o5
v32
n2
o5
v99
n2
n2
o5
o0
o5
v33
n2
o5
v99
n2
n2
o5
o0
o5
v34
n2
o5
v99
n2
n2
o5
o0
o5
v35
n2
o5
v99
n2
n2
o5
o0
o5
v36
n2
o5
v99
n2
n2
o5
o0
o5
v37
n2
o5
v99
n2
n2
o5
o0
o5
v38
n2
o5
v99
n2
n2
o5
o0
o5
v39
n2
o5
v99
n2
n2
o5
o0
o5
v40
n2
o5
v99
n2
n2
o5
o0
o5
v41
n2
o5
v99
n2
n2
o5
o0
o5
v42
n2
o5
v99
n2
n2
o5
o0
o5
v43
n2
o5
v99
n2
n2
o5
o0
o5
v44
n2
o5
v99
n2
n2
o5
o0
o5
v45
n2
o5
v99
n2
n2
o5
o0
o5
v46
n2
o5
v99
n2
n2
o5
o0
o5
v47
n2
o5
v99
n2
n2
o5
o0
o5
v48
n2
o5
v99
n2
n2
o5
o0
o5
v49
n2
o5
v99
n2
n2
o5
o0
o5
v50
n2
o5
v99
n2
n2
o5
o0
o5
v51
n2
o5
v99
n2
n2
o5
o0
o5
v52
n2
o5
v99
n2
n2
o5
o0
o5
v53
n2
o5
v99
n2
n2
o5
o0
o5
v54
n2
o5
v99
n2
n2
o5
o0
o5
v55
n2
o5
v99
n2
n2
o5
o0
o5
v56
n2
o5
v99
n2
n2
o5
o0
o5
v57
n2
o5
v99
n2
n2
o5
o0
o5
v58
n2
o5
v99
n2
n2
o5
o0
o5
v59
n2
o5
v99
n2
n2
o5
o0
o5
v60
n2
o5
v99
n2
n2
o5
o0
o5
v61
n2
o5
v99
n2
n2
o5
o0
o5
v62
n2
o5
v99
n2
n2
o5
o0
o5
v63
n2
o5
v99
n2
n2
o5
o0
o5
v64
n2
o5
v99
n2
n2
o5
o0
o5
v65
n2
o5
v99
n2
n2
o5
o0
o5
v66
n2
o5
v99
n2
n2
o5
o0
o5
v67
n2
o5
v99
n2
n2
o5
o0
o5
v68
n2
o5
v99
n2
n2
o5
o0
o5
v69
n2
o5
v99
n2
n2
o5
o0
o5
v70
n2
o5
v99
n2
n2
o5
o0
o5
v71
n2
o5
v99
n2
n2
o5
o0
o5
v72
n2
o5
v99
n2
n2
o5
o0
o5
v73
n2
o5
v99
n2
n2
o5
o0
o5
v74
n2
o5
v99
n2
n2
o5
o0
o5
v75
n2
o5
v99
n2
n2
o5
o0
o5
v76
n2
o5
v99
n2
n2
o5
o0
o5
v77
n2
o5
v99
n2
n2
o5
o0
o5
v78
n2
o5
v99
n2
n2
o5
o0
o5
v79
n2
o5
v99
n2
n2
o5
o0
o5
v80
n2
o5
v99
n2
n2
o5
o0
o5
v81
n2
o5
v99
n2
n2
o5
o0
o5
v82
n2
o5
v99
n2
n2
o5
o0
o5
v83
n2
o5
v99
n2
n2
o5
o0
o5
v84
n2
o5
v99
n2
n2
o5
o0
o5
v85
n2
o5
v99
n2
n2
o5
o0
o5
v86
n2
o5
v99
n2
n2
o5
o0
o5
v87
n2
o5
v99
n2
n2
o5
o0
o5
v88
n2
o5
v99
n2
n2
o5
o0
o5
v89
n2
o5
v99
n2
n2
o5
o0
o5
v90
n2
o5
v99
n2
n2
o5
o0
o5
v91
n2
o5
v99
n2
n2
o5
o0
o5
v92
n2
o5
v99
n2
n2
o5
o0
o5
v93
n2
o5
v99
n2
n2
o5
o0
o5
v94
n2
o5
v99
n2
n2
o5
o0
o5
v95
n2
o5
v99
n2
n2
o5
o0
o5
v96
n2
o5
v99
n2
n2
o5
o0
o5
v97
n2
o5
v99
n2
n2
o5
o0
o5
v98
n2
o5
v99
n2
n2
n297
x100
0 1.0
1 1.0
2 1.0
3 1.0
4 1.0
5 1.0
6 1.0
7 1.0
8 1.0
9 1.0
10 1.0
11 1.0
12 1.0
13 1.0
14 1.0
15 1.0
16 1.0
17 1.0
18 1.0
19 1.0
20 1.0
21 1.0
22 1.0
23 1.0
24 1.0
25 1.0
26 1.0
27 1.0
28 1.0
29 1.0
30 1.0
31 1.0
32 1.0
33 1.0
34 1.0
35 1.0
36 1.0
37 1.0
38 1.0
39 1.0
40 1.0
41 1.0
42 1.0
43 1.0
44 1.0
45 1.0
46 1.0
47 1.0
48 1.0
49 1.0
50 1.0
51 1.0
52 1.0
53 1.0
54 1.0
55 1.0
56 1.0
57 1.0
58 1.0
59 1.0
60 1.0
61 1.0
62 1.0
63 1.0
64 1.0
65 1.0
66 1.0
67 1.0
68 1.0
69 1.0
70 1.0
71 1.0
72 1.0
73 1.0
74 1.0
75 1.0
76 1.0
77 1.0
78 1.0
79 1.0
80 1.0
81 1.0
82 1.0
83 1.0
84 1.0
85 1.0
86 1.0
87 1.0
88 1.0
89 1.0
90 1.0
91 1.0
92 1.0
93 1.0
94 1.0
95 1.0
96 1.0
97 1.0
98 1.0
99 1.0
r
b
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
k99
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
G0 100
0 -4
1 -4
2 -4
3 -4
4 -4
5 -4
6 -4
7 -4
8 -4
9 -4
10 -4
11 -4
12 -4
13 -4
14 -4
15 -4
16 -4
17 -4
18 -4
19 -4
20 -4
21 -4
22 -4
23 -4
24 -4
25 -4
26 -4
27 -4
28 -4
29 -4
30 -4
31 -4
32 -4
33 -4
34 -4
35 -4
36 -4
37 -4
38 -4
39 -4
40 -4
41 -4
42 -4
43 -4
44 -4
45 -4
46 -4
47 -4
48 -4
49 -4
50 -4
51 -4
52 -4
53 -4
54 -4
55 -4
56 -4
57 -4
58 -4
59 -4
60 -4
61 -4
62 -4
63 -4
64 -4
65 -4
66 -4
67 -4
68 -4
69 -4
70 -4
71 -4
72 -4
73 -4
74 -4
75 -4
76 -4
77 -4
78 -4
79 -4
80 -4
81 -4
82 -4
83 -4
84 -4
85 -4
86 -4
87 -4
88 -4
89 -4
90 -4
91 -4
92 -4
93 -4
94 -4
95 -4
96 -4
97 -4
98 -4
99 0
