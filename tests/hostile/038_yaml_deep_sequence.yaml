name: msd
assumptions: <<<5000*[>>><<<5000*]>>>
