# Regression (issue 11): deep nesting gave 'YAML syntax error: bad file'; now 'nesting deeper
# than 64 levels' (flow and block).
scenario: limits
robot: ../../robots/puma560/puma560.yaml
initial: {q_deg: [20, -30, 150, 0, -25, 0]}
trajectory: {waypoints: [{duration_s: 1, q_deg: [0, 0, 0, 0, 0, 0]}]}
strategy: {name: osc_plain}
duration_s: 1
description: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]
x:
 k:
  k:
   k:
    k:
     k:
      k:
       k:
        k:
         k:
          k:
           k:
            k:
             k:
              k:
               k:
                k:
                 k:
                  k:
                   k:
                    k:
                     k:
                      k:
                       k:
                        k:
                         k:
                          k:
                           k:
                            k:
                             k:
                              k:
                               k:
                                k:
                                 k:
                                  k:
                                   k:
                                    k:
                                     k:
                                      k:
                                       k:
                                        k:
                                         k:
                                          k:
                                           k:
                                            k:
                                             k:
                                              k:
                                               k:
                                                k:
                                                 k:
                                                  k:
                                                   k:
                                                    k:
                                                     k:
                                                      k:
                                                       k:
                                                        k:
                                                         k:
                                                          k:
                                                           k:
                                                            k:
                                                             k:
                                                              k:
                                                               k:
                                                                k:
                                                                 k:
                                                                  k:
                                                                   k:
                                                                    k:
                                                                     k:
