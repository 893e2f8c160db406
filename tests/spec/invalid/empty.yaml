# expect: 1:1: the task file is empty
# nothing but comments
