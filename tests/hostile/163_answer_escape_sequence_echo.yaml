student: "\e]0;pwned\a\e[2J"
order: "\e[31m2"
